// ContactDemo: wrench of a known contact (ftsense::wrenchFromContact) plus sensor noise, then
// the contact point detected from it.
#include "bioaware/server/contact_demo.hpp"

#include <cmath>

#include "bioaware/ftsense/contact.hpp"

namespace bioaware::server {

namespace {
constexpr double kRadius = 0.010;            // fingertip patch: sphere of 10 mm
constexpr double kCentreZ = 0.020;           // its centre 20 mm above the sensor origin
constexpr double kForceNoise = 2e-3;         // N, per axis
constexpr double kTorqueNoise = 5e-5;        // N m, per axis
}  // namespace

Json ContactDemo::describe() const {
  return Json{{"name", "F/T sensor"}, {"kind", "ft"}, {"simulated", true}, {"link", ""},
              {"controller", "contact detection (6.14)-(6.16)"}};
}

ftsense::Surface ContactDemo::patch() {
  return ftsense::Surface::sphere(kRadius, Eigen::Vector3d(0.0, 0.0, kCentreZ));
}

ftsense::SensorWrench ContactDemo::measure(double t, double force_scale, Eigen::Vector3d* true_point) {
  const ftsense::Surface surface = patch();
  // The contact wanders over the upper cap (polar angle up to ~50 deg), pressing along -n with
  // 0.5..1.5 N and a tangential part of 20 %.
  const double polar = 0.45 + 0.4 * std::sin(0.37 * t), azimuth = 0.8 * t;
  const Eigen::Vector3d n(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
  const Eigen::Vector3d c = surface.center_m + kRadius * n;
  const Eigen::Vector3d tangent = Eigen::Vector3d(-std::sin(azimuth), std::cos(azimuth), 0.0);
  const double magnitude = force_scale * (1.0 + 0.5 * std::sin(1.3 * t));
  const Eigen::Vector3d f = magnitude * (-n + 0.2 * std::sin(0.9 * t) * tangent);
  ftsense::SensorWrench w = ftsense::wrenchFromContact(surface, c, f, 0.0);
  for (int i = 0; i < 3; ++i) {
    w.force_N[i] += kForceNoise * unit_(rng_);
    w.moment_Nm[i] += kTorqueNoise * unit_(rng_);
  }
  if (true_point) *true_point = c;
  return w;
}

Json ContactDemo::at(double t) {
  const ftsense::Surface surface = patch();
  Eigen::Vector3d c;
  const ftsense::SensorWrench w = measure(t, 1.0, &c);
  const ftsense::ContactResult r = ftsense::contact(surface, w);
  auto mm = [](const Eigen::Vector3d& v) { return Json::array({v.x() * 1e3, v.y() * 1e3, v.z() * 1e3}); };
  Json out{{"type", "contact"},
           {"t_s", t},
           {"sphere", {{"radius_mm", kRadius * 1e3}, {"centre_mm", mm(surface.center_m)}}},
           {"true_point_mm", mm(c)},
           {"force_N", Json::array({w.force_N.x(), w.force_N.y(), w.force_N.z()})},
           {"status", ftsense::describe(r.status)},
           {"contact", r.contact()}};
  if (r.contact()) {
    out["point_mm"] = mm(r.point_m);
    out["normal"] = Json::array({r.normal.x(), r.normal.y(), r.normal.z()});
    out["error_mm"] = (r.point_m - c).norm() * 1e3;
  }
  return out;
}

}  // namespace bioaware::server
