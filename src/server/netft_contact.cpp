// NetFtContact: the Net F/T's latest record, kept by a reader thread, and the contact point
// detected from it on the server's thread.
#include "bioaware/server/netft_contact.hpp"

#include <chrono>

#include "bioaware/core/error.hpp"
#include "bioaware/ftsense/contact.hpp"

namespace bioaware::server {

namespace {
double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
/// A record older than this is shown as stale (the sensor stopped sending).
constexpr double kStale_s = 0.5;
}  // namespace

NetFtContact::NetFtContact(const NetFtContactOptions& options) : opt_(options) {
  try {
    stream_ = std::make_unique<devices::NetFtStream>(opt_.netft, opt_.bias);
  } catch (const InputError& e) {
    throw InputError("netft.host", e.what());
  }
}

NetFtContact::~NetFtContact() { stopThread(); }

void NetFtContact::startThread() {
  if (thread_.joinable()) return;
  stop_.store(false);
  stream_->start();
  thread_ = std::thread([this] { run(); });
}

void NetFtContact::stopThread() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void NetFtContact::run() {
  while (!stop_.load(std::memory_order_acquire)) {
    devices::NetFtSample s;
    if (stream_->read(s) != devices::ReadStatus::Ok) continue;  // at most netft.timeout_s
    std::lock_guard<std::mutex> lock(mutex_);
    wrench_ = s.wrench;
    status_word_ = s.status;
    ft_sequence_ = s.ft_sequence;
    last_t_ = nowSeconds();
    samples_.fetch_add(1, std::memory_order_relaxed);
  }
}

Json NetFtContact::describe() const {
  return Json{{"name", "ATI Net F/T"}, {"kind", "ft"}, {"simulated", false},
              {"link", opt_.netft.host + ":" + std::to_string(opt_.netft.port)},
              {"controller", "contact detection (6.14)-(6.16)"}};
}

Json measuredContactJson(double t, const Eigen::Matrix<double, 6, 1>& w, double age, double min_force_N,
                         double sphere_radius, const Eigen::Vector3d& sphere_centre, const std::string& no_data) {
  ftsense::Surface surface{ftsense::Sphere{sphere_radius}, {}};
  surface.X_SF.p_SF = sphere_centre;
  auto mm = [](const Eigen::Vector3d& v) { return Json::array({v.x() * 1e3, v.y() * 1e3, v.z() * 1e3}); };
  Json out{{"type", "contact"},
           {"t_s", t},
           {"sphere", {{"radius_mm", sphere_radius * 1e3}, {"centre_mm", mm(sphere_centre)}}},
           {"true_point_mm", nullptr}};
  out["stale"] = age < 0.0 || age > kStale_s;
  if (age < 0.0) {
    out["force_N"] = Json::array({0.0, 0.0, 0.0});
    out["status"] = no_data;
    out["contact"] = false;
    return out;
  }
  ftsense::Wrench wr;
  wr.f = w.head<3>();
  wr.m = w.tail<3>();
  ftsense::ContactOptions copts;
  copts.min_force_N = min_force_N;
  const ftsense::ContactResult r = ftsense::detectContact(surface, wr, copts);
  out["force_N"] = Json::array({wr.f.x(), wr.f.y(), wr.f.z()});
  out["status"] = age > kStale_s ? "stale: no record for " + std::to_string(age) + " s" : ftsense::describe(r.status);
  out["contact"] = r.contact() && age <= kStale_s;
  if (r.contact()) {
    out["point_mm"] = mm(r.point);
    out["normal"] = Json::array({r.normal.x(), r.normal.y(), r.normal.z()});
  }
  return out;
}

Json NetFtContact::at(double t) {
  Eigen::Matrix<double, 6, 1> w;
  std::uint32_t status_word, seq;
  double last;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    w = wrench_;
    status_word = status_word_;
    seq = ft_sequence_;
    last = last_t_;
  }
  Json out = measuredContactJson(t, w, last < 0.0 ? -1.0 : nowSeconds() - last, opt_.min_force_N, opt_.sphere_radius,
                                 opt_.sphere_centre, "no data from the Net F/T yet");
  out["source"] = "netft";
  out["samples"] = samples();
  out["ft_sequence"] = seq;
  out["sensor_status"] = status_word;
  return out;
}

}  // namespace bioaware::server
