// `bioaware ftsense contact|calibrate|evaluate|stream`: contact points from wrenches (6.14)-(6.16),
// calibration of the 36-axis sensorized object (6.1)-(6.13), live contact points from a sensor.
#include <iostream>
#include <iterator>

#include "bioaware/core/error.hpp"
#include "bioaware/ftsense/contact.hpp"
#include "bioaware/ftsense/surface_json.hpp"
#include "cmd_ftsense.hpp"
#include "commands.hpp"

namespace bioaware::cli {

Json contactResultToJson(const ftsense::ContactResult& r) {
  if (!r.contact()) return Json{{"contact", false}, {"reason", ftsense::describe(r.status)}};
  return Json{{"contact", true},
              {"point_m", toJson(r.point)},
              {"force_N", toJson(r.force)},
              {"normal_torque_Nm", r.normal_torque},
              {"normal", toJson(r.normal)}};
}

namespace {

Json runContact(const Json& request) {
  json::onlyKeys(request, "", {"surface", "min_force_N", "wrenches"});
  const ftsense::Surface surface = ftsense::surfaceFromJson(json::member(request, "surface", ""), "surface");
  ftsense::ContactOptions options;
  if (const Json* m = json::optional(request, "min_force_N")) {
    options.min_force_N = json::number(*m, "min_force_N");
    if (options.min_force_N < 0.0) throw InputError("min_force_N", "must be >= 0, got " + showValue(options.min_force_N));
  }
  const Json& wrenches = json::member(request, "wrenches", "");
  if (!wrenches.is_array()) throw InputError("wrenches", "expected an array of [fx,fy,fz,mx,my,mz]");
  Json results = Json::array();
  for (std::size_t i = 0; i < wrenches.size(); ++i) {
    const Eigen::VectorXd v = json::vector(wrenches[i], "wrenches[" + std::to_string(i) + "]", 6);
    ftsense::Wrench w;
    w.f = v.head<3>();
    w.m = v.tail<3>();
    results.push_back(contactResultToJson(ftsense::detectContact(surface, w, options)));
  }
  return Json{{"results", results}};
}

}  // namespace

void addFtsense(CLI::App& app) {
  auto* ft = app.add_subcommand("ftsense", "Force/torque sensing: contact points, calibration, streaming (thesis ch. 6)");
  ft->require_subcommand(1);

  auto json = std::make_shared<bool>(false);
  auto* contact = ft->add_subcommand(
      "contact", "Contact centroid from wrenches on a known surface: request JSON on stdin\n"
                 "{\"surface\":SPEC,\"wrenches\":[[fx,fy,fz,mx,my,mz],...]} (N, N·m, sensor frame)");
  contact->add_flag("--json", *json, "Print one JSON object");
  contact->callback([json] {
    const std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
    emit(runContact(json::parse(text, "stdin")), *json);
  });

  addFtsenseCalibration(*ft);
  addFtsenseStream(*ft);

}

}  // namespace bioaware::cli
