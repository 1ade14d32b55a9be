// `ftsense contact` requests: checked reading, one contact detection (6.14)-(6.16) per wrench.
#include "bioaware/ftsense/contact_request.hpp"

#include "bioaware/core/error.hpp"
#include "bioaware/ftsense/surface_json.hpp"

namespace bioaware::ftsense {

Json contactResultToJson(const ContactResult& r) {
  if (!r.contact()) return Json{{"contact", false}, {"reason", describe(r.status)}};
  return Json{{"contact", true},
              {"point_m", toJson(r.point)},
              {"force_N", toJson(r.force)},
              {"normal_torque_Nm", r.normal_torque_N_m},
              {"normal", toJson(r.normal)}};
}

Json contactRequest(const Json& request) {
  json::onlyKeys(request, "", {"surface", "min_force_N", "wrenches"});
  const Surface surface = surfaceFromJson(json::member(request, "surface", ""), "surface");
  ContactOptions options;
  if (const Json* m = json::optional(request, "min_force_N")) {
    options.min_force_N = json::number(*m, "min_force_N");
    if (options.min_force_N < 0.0) throw InputError("min_force_N", "must be >= 0, got " + showValue(options.min_force_N));
  }
  const Json& wrenches = json::member(request, "wrenches", "");
  if (!wrenches.is_array()) throw InputError("wrenches", "expected an array of [fx,fy,fz,mx,my,mz]");
  Json results = Json::array();
  for (std::size_t i = 0; i < wrenches.size(); ++i) {
    const Eigen::VectorXd v = json::vector(wrenches[i], "wrenches[" + std::to_string(i) + "]", 6);
    Wrench w;
    w.f = v.head<3>();
    w.m = v.tail<3>();
    results.push_back(contactResultToJson(detectContact(surface, w, options)));
  }
  return Json{{"results", results}};
}

}  // namespace bioaware::ftsense
