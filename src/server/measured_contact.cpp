// MeasuredContact: the reader thread and the latest wrench; the contact message detected on it.
#include "bioaware/server/measured_contact.hpp"

#include <chrono>

#include "bioaware/ftsense/contact.hpp"

namespace bioaware::server {
namespace {
/// A record older than this is shown as stale (the sensor stopped sending).
constexpr double kStale_s = 0.5;
}  // namespace

Json measuredContactJson(double t, const Eigen::Matrix<double, 6, 1>& w, double age, double min_force_N,
                         double sphere_radius_m, const Eigen::Vector3d& sphere_centre_m, const std::string& no_data) {
  const ftsense::Surface surface = ftsense::Surface::sphere(sphere_radius_m, sphere_centre_m);
  auto mm = [](const Eigen::Vector3d& v) { return Json::array({v.x() * 1e3, v.y() * 1e3, v.z() * 1e3}); };
  Json out{{"type", "contact"},
           {"t_s", t},
           {"sphere", {{"radius_mm", sphere_radius_m * 1e3}, {"centre_mm", mm(sphere_centre_m)}}},
           {"true_point_mm", nullptr}};
  out["stale"] = age < 0.0 || age > kStale_s;
  if (age < 0.0) {
    out["force_N"] = Json::array({0.0, 0.0, 0.0});
    out["status"] = no_data;
    out["contact"] = false;
    return out;
  }
  const ftsense::SensorWrench wr{w.head<3>(), w.tail<3>()};
  ftsense::ContactOptions copts;
  copts.min_force_N = min_force_N;
  const ftsense::ContactResult r = ftsense::contact(surface, wr, copts);
  out["force_N"] = Json::array({wr.force_N.x(), wr.force_N.y(), wr.force_N.z()});
  out["status"] = age > kStale_s ? "stale: no record for " + std::to_string(age) + " s" : ftsense::describe(r.status);
  out["contact"] = r.contact() && age <= kStale_s;
  if (r.contact()) {
    out["point_mm"] = mm(r.point_m);
    out["normal"] = Json::array({r.normal.x(), r.normal.y(), r.normal.z()});
  }
  return out;
}

MeasuredContact::MeasuredContact(double min_force_N, double sphere_radius_m, const Eigen::Vector3d& sphere_centre_m,
                                 std::string no_data)
    : min_force_N_(min_force_N), sphere_radius_m_(sphere_radius_m), sphere_centre_m_(sphere_centre_m), no_data_(std::move(no_data)) {}

MeasuredContact::~MeasuredContact() { stopThread(); }

double MeasuredContact::steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void MeasuredContact::startThread() {
  if (thread_.joinable()) return;
  stop_.store(false);
  starting();
  thread_ = std::thread([this] {
    while (!stop_.load(std::memory_order_acquire)) readSome();
  });
}

void MeasuredContact::stopThread() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

Json MeasuredContact::at(double t) {
  std::lock_guard<std::mutex> lock(mutex_);
  Json out = measuredContactJson(t, wrench_, last_t_s_ < 0.0 ? -1.0 : steadySeconds() - last_t_s_, min_force_N_,
                                 sphere_radius_m_, sphere_centre_m_, no_data_);
  out["samples"] = samples();
  annotate(out);
  return out;
}

}  // namespace bioaware::server
