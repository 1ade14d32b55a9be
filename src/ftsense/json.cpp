// ftsense's JSON: surface SPECs and pads, contact requests and results, calibration reports;
// every key checked on reading and named with its path on error.
#include "bioaware/ftsense/json.hpp"

#include <map>

#include "bioaware/core/error.hpp"

namespace bioaware::ftsense {
namespace {

double numberAt(const Json& j, const std::string& key, const std::string& path) {
  return json::number(json::member(j, key, path), path + "." + key);
}

Eigen::Vector3d vector3At(const Json& j, const std::string& key, const std::string& path) {
  return json::vector(json::member(j, key, path), path + "." + key, 3);
}

}  // namespace

Pad padFromJson(const Json& j, const std::string& path) {
  Pad pad;
  pad.model = parsePadModel(json::string(json::member(j, "model", path), path + ".model"), path + ".model");
  static const std::map<PadModel, std::vector<std::string>> kKeys = {
      {PadModel::None, {"model"}},
      {PadModel::Hooke, {"model", "thickness_m", "stiffness_N_per_m"}},
      {PadModel::Quadratic, {"model", "thickness_m", "stiffness_N_per_m", "stiffness_N_per_m2"}},
      {PadModel::Power, {"model", "thickness_m", "force_at_thickness_N", "exponent"}}};
  json::onlyKeys(j, path, kKeys.at(pad.model));
  if (pad.model == PadModel::None) return pad;
  pad.thickness_m = numberAt(j, "thickness_m", path);
  if (pad.model == PadModel::Power) {
    pad.force_at_thickness_N = numberAt(j, "force_at_thickness_N", path);
    pad.exponent = numberAt(j, "exponent", path);
  } else {
    pad.stiffness_N_per_m = numberAt(j, "stiffness_N_per_m", path);
    if (pad.model == PadModel::Quadratic) pad.stiffness_N_per_m2 = numberAt(j, "stiffness_N_per_m2", path);
  }
  checkPad(pad, path);
  return pad;
}

Json padToJson(const Pad& pad) {
  Json j{{"model", toString(pad.model)}};
  if (!pad.soft()) return j;
  j["thickness_m"] = pad.thickness_m;
  if (pad.model == PadModel::Power) {
    j["force_at_thickness_N"] = pad.force_at_thickness_N;
    j["exponent"] = pad.exponent;
  } else {
    j["stiffness_N_per_m"] = pad.stiffness_N_per_m;
    if (pad.model == PadModel::Quadratic) j["stiffness_N_per_m2"] = pad.stiffness_N_per_m2;
  }
  return j;
}

Surface surfaceFromJson(const Json& spec, const std::string& path) {
  const std::string type = json::string(json::member(spec, "type", path), path + ".type");
  // The keys of each type, and the placement every type takes: a key of another type, or a
  // misspelt one, would otherwise be ignored.
  static const std::map<std::string, std::vector<std::string>> kKeys = {
      {"ellipsoid", {"A", "R", "R_m", "semi_axes_m"}}, {"sphere", {"radius_m"}},
      {"cylinder", {"radius_m", "axis"}},              {"plane", {"normal", "offset_m"}},
      {"superquadric", {"semi_axes_m", "e1", "e2"}}};
  const auto keys = kKeys.find(type);
  if (keys == kKeys.end()) {
    throw InputError(path + ".type", "unknown surface type " + showValue(type) +
                                         " (ellipsoid, sphere, cylinder, plane, superquadric)");
  }
  std::vector<std::string> allowed = keys->second;
  allowed.insert(allowed.end(), {"type", "center_m", "rotation", "pad"});
  json::onlyKeys(spec, path, allowed);
  Surface s;
  if (type == "ellipsoid") {
    if (json::optional(spec, "semi_axes_m")) {
      if (json::optional(spec, "A")) throw InputError(path + ".A", "give either A and R or semi_axes_m, not both");
      s.shape = Ellipsoid::fromSemiAxes(checkedSemiAxes(vector3At(spec, "semi_axes_m", path), path + ".semi_axes_m"));
    } else {
      Ellipsoid e;
      e.A = json::matrix(json::member(spec, "A", path), path + ".A", 3, 3);
      const char* key = spec.contains("R_m") ? "R_m" : "R";
      e.R = numberAt(spec, key, path);
      if (!(e.R > 0.0)) throw InputError(path + "." + key, "must be > 0, got " + showValue(e.R));
      s.shape = e;
    }
  } else if (type == "sphere") {
    s.shape = Sphere{numberAt(spec, "radius_m", path)};
  } else if (type == "cylinder") {
    s.shape = Cylinder{numberAt(spec, "radius_m", path), vector3At(spec, "axis", path)};
  } else if (type == "plane") {
    s.shape = Plane{vector3At(spec, "normal", path), numberAt(spec, "offset_m", path)};
  } else {
    s.shape = Superquadric{vector3At(spec, "semi_axes_m", path), numberAt(spec, "e1", path), numberAt(spec, "e2", path)};
  }
  if (json::optional(spec, "center_m")) s.center_m = vector3At(spec, "center_m", path);
  if (json::optional(spec, "rotation")) s.rotation = json::matrix(spec["rotation"], path + ".rotation", 3, 3);
  if (const Json* pad = json::optional(spec, "pad")) s.pad = padFromJson(*pad, path + ".pad");
  checkSurface(s, path);
  return s;
}

Json surfaceToJson(const Surface& surface) {
  Json j;
  std::visit(
      [&](const auto& shape) {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, Ellipsoid>) {
          j = {{"type", "ellipsoid"}, {"A", matrixToJson(shape.A)}, {"R", shape.R}};
        } else if constexpr (std::is_same_v<T, Sphere>) {
          j = {{"type", "sphere"}, {"radius_m", shape.radius_m}};
        } else if constexpr (std::is_same_v<T, Cylinder>) {
          j = {{"type", "cylinder"}, {"radius_m", shape.radius_m}, {"axis", toJson(shape.axis)}};
        } else if constexpr (std::is_same_v<T, Plane>) {
          j = {{"type", "plane"}, {"normal", toJson(shape.normal)}, {"offset_m", shape.offset_m}};
        } else {
          j = {{"type", "superquadric"}, {"semi_axes_m", toJson(shape.semi_axes_m)}, {"e1", shape.e1}, {"e2", shape.e2}};
        }
      },
      surface.shape);
  j["center_m"] = toJson(surface.center_m);
  j["rotation"] = matrixToJson(surface.rotation);
  if (surface.pad.soft()) j["pad"] = padToJson(surface.pad);
  return j;
}

ContactRequest contactRequestFromJson(const Json& request) {
  json::onlyKeys(request, "", {"surface", "min_force_N", "friction_coefficient", "wrenches"});
  ContactRequest r;
  r.surface = surfaceFromJson(json::member(request, "surface", ""), "surface");
  if (const Json* m = json::optional(request, "min_force_N")) {
    r.options.min_force_N = json::number(*m, "min_force_N");
    if (r.options.min_force_N < 0.0) throw InputError("min_force_N", "must be >= 0, got " + showValue(r.options.min_force_N));
  }
  if (const Json* mu = json::optional(request, "friction_coefficient")) {
    r.options.friction_coefficient = json::number(*mu, "friction_coefficient");
    if (!(r.options.friction_coefficient >= 0.0)) {
      throw InputError("friction_coefficient", "must be >= 0, got " + showValue(r.options.friction_coefficient));
    }
  }
  const Json& wrenches = json::member(request, "wrenches", "");
  if (!wrenches.is_array()) throw InputError("wrenches", "expected an array of [fx,fy,fz,mx,my,mz]");
  r.wrenches.reserve(wrenches.size());
  for (std::size_t i = 0; i < wrenches.size(); ++i) {
    const Eigen::VectorXd v = json::vector(wrenches[i], "wrenches[" + std::to_string(i) + "]", 6);
    r.wrenches.push_back({v.head<3>(), v.tail<3>()});
  }
  return r;
}

Json contactResultToJson(const ContactResult& r) {
  Json j{{"contact", r.contact()}, {"status", toString(r.status)}, {"reason", describe(r.status)}};
  if (r.contact()) {
    j["point_m"] = toJson(r.point_m);
    j["force_N"] = toJson(r.force_N);
    j["normal"] = toJson(r.normal);
    j["normal_torque_Nm"] = r.normal_torque_Nm;
    j["indentation_m"] = r.indentation_m;
  }
  j["normal_force_N"] = r.normal_force_N;
  j["tangential_force_N"] = r.tangential_force_N;
  j["torsion_Nm"] = r.torsion_Nm;
  j["friction_ratio"] = r.friction_ratio;
  if (r.inside_friction_cone) j["inside_friction_cone"] = *r.inside_friction_cone;
  j["residual"] = r.residual;
  j["iterations"] = r.iterations;
  return j;
}

Json contactResultsToJson(const std::vector<ContactResult>& results) {
  Json out = Json::array();
  for (const ContactResult& r : results) out.push_back(contactResultToJson(r));
  return Json{{"results", out}};
}

Json contactRequest(const Json& request) { return contactResultsToJson(contact(contactRequestFromJson(request))); }

Json calibrationToJson(const Calibration& cal) {
  const CalibrationDiagnostics& d = cal.diagnostics;
  return Json{{"method", methodName(cal.method)},
              {"matrix", matrixToJson(cal.C)},
              {"bias", toJson(cal.bias)},
              {"fit_rms_percent_fs", cal.fit_rms_percent_fs},
              {"diagnostics",
               {{"samples", d.samples},
                {"samples_per_face", d.samples_per_face},
                {"gauge_rank", d.gauge_rank},
                {"unknowns", d.unknowns},
                {"condition", d.condition},
                {"notes", d.notes}}}};
}

Json evaluationToJson(const Calibration& cal, const Evaluation& e) {
  static const char* kAxis[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  Json faces = Json::array();
  for (int f = 0; f < 6; ++f) {
    Json axes;
    for (int a = 0; a < 6; ++a) axes[kAxis[a]] = e.rms_percent_fs(f, a);
    faces.push_back(Json{{"face", f + 1}, {"rms_percent_fs", axes}});
  }
  return Json{{"method", methodName(cal.method)}, {"faces", faces}, {"overall_rms_percent_fs", e.overall_rms_percent_fs}};
}

Json atiCalibrationToJson(const AtiCalibration& cal) {
  const Vector6d& t = cal.tool_transform;
  return Json{{"format", "ati"},
              {"serial", cal.serial},
              {"body_style", cal.body_style},
              {"part_number", cal.part_number},
              {"cal_date", cal.cal_date},
              {"file_units",
               {{"force", cal.force_units}, {"torque", cal.torque_units}, {"distance", cal.dist_units}, {"angle", cal.angle_units}}},
              {"gauges", cal.gauges},
              {"tool_transform",
               {{"dx_m", t[0]}, {"dy_m", t[1]}, {"dz_m", t[2]}, {"rx_rad", t[3]}, {"ry_rad", t[4]}, {"rz_rad", t[5]}}},
              {"max_load",
               {{"fx_N", cal.max_load[0]},
                {"fy_N", cal.max_load[1]},
                {"fz_N", cal.max_load[2]},
                {"tx_Nm", cal.max_load[3]},
                {"ty_Nm", cal.max_load[4]},
                {"tz_Nm", cal.max_load[5]}}},
              {"matrix_N_Nm_per_V", matrixToJson(cal.matrix)},
              {"temperature_compensation", cal.temperature_compensation ? "in the file, not applied" : "none"}};
}

Json atiEvaluationToJson(const AtiEvaluation& e) {
  Json wrenches = Json::array();
  for (Eigen::Index k = 0; k < e.wrenches.rows(); ++k) wrenches.push_back(toJson(e.wrenches.row(k).transpose()));
  return Json{{"samples", e.wrenches.rows()}, {"bias_samples", e.bias_samples}, {"bias_V", toJson(e.bias_V)},
              {"columns", atiWrenchColumns()}, {"wrenches", wrenches},   {"over_range", e.over_range}};
}

}  // namespace bioaware::ftsense
