// Checked reading of surface SPECs (JSON) for the CLI.
#include "bioaware/ftsense/surface_json.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <map>

#include "bioaware/core/error.hpp"

namespace bioaware::ftsense {
namespace {

double positive(const Json& spec, const std::string& key, const std::string& path) {
  const double v = json::number(json::member(spec, key, path), path + "." + key);
  if (!(v > 0.0)) throw InputError(path + "." + key, "must be > 0, got " + showValue(v));
  return v;
}

Eigen::Vector3d unit(const Json& spec, const std::string& key, const std::string& path) {
  const Eigen::Vector3d v = json::vector(json::member(spec, key, path), path + "." + key, 3);
  if (!(v.norm() > 1e-12)) throw InputError(path + "." + key, "must be a non-zero vector");
  return v.normalized();
}

}  // namespace

Surface surfaceFromJson(const Json& spec, const std::string& path) {
  const std::string type = json::string(json::member(spec, "type", path), path + ".type");
  // The keys of each type, and the placement every type takes: a key of another type, or a
  // misspelt one, would otherwise be ignored.
  static const std::map<std::string, std::vector<std::string>> kKeys = {
      {"ellipsoid", {"A", "R", "R_m"}},          {"sphere", {"radius_m"}},
      {"cylinder", {"radius_m", "axis"}},        {"plane", {"normal", "offset_m"}},
      {"superquadric", {"semi_axes_m", "e1", "e2"}}};
  if (const auto k = kKeys.find(type); k != kKeys.end()) {
    std::vector<std::string> allowed = k->second;
    allowed.insert(allowed.end(), {"type", "center_m", "rotation"});
    json::onlyKeys(spec, path, allowed);
  }
  Surface s;
  if (type == "ellipsoid") {
    Ellipsoid e;
    e.A = json::matrix(json::member(spec, "A", path), path + ".A", 3, 3);
    const double scale = e.A.cwiseAbs().maxCoeff();
    if (!(std::abs(e.A.determinant()) > 1e-12 * scale * scale * scale)) {
      throw InputError(path + ".A", "must be invertible (det = " + showValue(e.A.determinant()) + ")");
    }
    e.R_m = positive(spec, spec.contains("R_m") ? "R_m" : "R", path);
    s.shape = e;
  } else if (type == "sphere") {
    s.shape = Sphere{positive(spec, "radius_m", path)};
  } else if (type == "cylinder") {
    s.shape = Cylinder{positive(spec, "radius_m", path), unit(spec, "axis", path)};
  } else if (type == "plane") {
    Plane p;
    p.normal = unit(spec, "normal", path);
    p.offset_m = json::number(json::member(spec, "offset_m", path), path + ".offset_m");
    s.shape = p;
  } else if (type == "superquadric") {
    Superquadric q;
    q.semi_axes_m = json::vector(json::member(spec, "semi_axes_m", path), path + ".semi_axes_m", 3);
    for (int i = 0; i < 3; ++i) {
      if (!(q.semi_axes_m[i] > 0.0)) {
        throw InputError(path + ".semi_axes_m[" + std::to_string(i) + "]", "must be > 0, got " + showValue(q.semi_axes_m[i]));
      }
    }
    for (const char* key : {"e1", "e2"}) {
      const double e = json::number(json::member(spec, key, path), path + "." + key);
      if (!(e > 0.0 && e < 2.0)) throw InputError(path + "." + key, "must be in (0, 2), got " + showValue(e));
      (std::string(key) == "e1" ? q.e1 : q.e2) = e;
    }
    s.shape = q;
  } else {
    throw InputError(path + ".type", "unknown surface type " + showValue(type) +
                                         " (ellipsoid, sphere, cylinder, plane, superquadric)");
  }
  if (const Json* c = json::optional(spec, "center_m")) s.X_SF.p_SF = json::vector(*c, path + ".center_m", 3);
  if (const Json* r = json::optional(spec, "rotation")) {
    const Eigen::Matrix3d R = json::matrix(*r, path + ".rotation", 3, 3);
    const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (err > 1e-6 || R.determinant() < 0.0) {
      throw InputError(path + ".rotation", "must be a rotation matrix (orthonormal, det +1)");
    }
    s.X_SF.R_SF = R;
  }
  return s;
}

Json surfaceToJson(const Surface& surface) {
  Json j;
  std::visit(
      [&](const auto& shape) {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, Ellipsoid>) {
          j = {{"type", "ellipsoid"}, {"A", matrixToJson(shape.A)}, {"R", shape.R_m}};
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
  j["center_m"] = toJson(surface.X_SF.p_SF);
  j["rotation"] = matrixToJson(surface.X_SF.R_SF);
  return j;
}

}  // namespace bioaware::ftsense
