// The Contact page's message: detection (6.14)-(6.16) on the latest wrench, truth when known.
#include "bioaware/server/contact_view.hpp"

#include <variant>

#include "bioaware/ftsense/contact.hpp"

namespace bioaware::server {

namespace {
Json millimetres(const Eigen::Vector3d& v) { return Json::array({v.x() * 1e3, v.y() * 1e3, v.z() * 1e3}); }
}  // namespace

Json contactJson(double t, const Eigen::Matrix<double, 6, 1>& w, double age, const ftsense::Surface& patch,
                 double min_force_N, const std::string& no_data, const Eigen::Vector3d* true_point) {
  const auto* sphere = std::get_if<ftsense::Sphere>(&patch.shape);
  Json out{{"type", "contact"},
           {"t_s", t},
           {"sphere", {{"radius_mm", sphere ? sphere->radius_m * 1e3 : 0.0}, {"centre_mm", millimetres(patch.center_m)}}},
           {"true_point_mm", true_point ? millimetres(*true_point) : Json(nullptr)}};
  out["stale"] = age < 0.0 || age > kContactStale_s;
  if (age < 0.0) {
    out["force_N"] = Json::array({0.0, 0.0, 0.0});
    out["status"] = no_data;
    out["contact"] = false;
    return out;
  }
  const ftsense::SensorWrench wr{w.head<3>(), w.tail<3>()};
  ftsense::ContactOptions copts;
  copts.min_force_N = min_force_N;
  const ftsense::ContactResult r = ftsense::contact(patch, wr, copts);
  out["force_N"] = Json::array({w[0], w[1], w[2]});
  out["status"] = age > kContactStale_s ? "stale: no record for " + std::to_string(age) + " s" : ftsense::describe(r.status);
  out["contact"] = r.contact() && age <= kContactStale_s;
  if (r.contact()) {
    out["point_mm"] = millimetres(r.point_m);
    out["normal"] = Json::array({r.normal.x(), r.normal.y(), r.normal.z()});
    if (true_point) out["error_mm"] = (r.point_m - *true_point).norm() * 1e3;
  }
  return out;
}

Json contactJson(double t, const runtime::FtStream& stream) {
  const runtime::FtSource& source = stream.source();
  const runtime::FtSourceInfo& info = source.info();
  runtime::FtSample s;
  double age = -1.0;
  const bool have = stream.latest(s, age);
  Json out = contactJson(t, s.wrench, have ? age : -1.0, source.patch(), source.minForce_N(), info.no_data,
                         have && s.has_truth ? &s.true_point_m : nullptr);
  out["samples"] = stream.samples();
  out["source"] = info.source;
  if (info.source == "netft") {
    out["ft_sequence"] = s.sequence;
    out["sensor_status"] = s.status;
  }
  const Json annotations = source.annotations();  // kept: items() refers into it
  for (const auto& [key, value] : annotations.items()) out[key] = value;
  return out;
}

}  // namespace bioaware::server
