// The sensorized-object and Nano17 models: loading, gauge readings, wrench transforms.
#include "bioaware/ftsense/sensor_model.hpp"
#include "bioaware/ftsense/model_text.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "bioaware/core/error.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/core/yaml.hpp"

namespace bioaware::ftsense {

std::string defaultSensorModelPath() {
  return findModel("sensors/sensorized_object.yaml").string();
}

namespace {

/// Face i (1..6) of the cube: +x, -x, +y, -y, +z, -z, each frame's z out of the face.
std::array<Pose, kFaces> cubeFaces(double side) {
  const Eigen::Vector3d normals[kFaces] = {Eigen::Vector3d::UnitX(),  -Eigen::Vector3d::UnitX(),
                                           Eigen::Vector3d::UnitY(),  -Eigen::Vector3d::UnitY(),
                                           Eigen::Vector3d::UnitZ(),  -Eigen::Vector3d::UnitZ()};
  std::array<Pose, kFaces> faces;
  for (int i = 0; i < kFaces; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), normals[i]);
    faces[i].R_SF = q.toRotationMatrix();
    faces[i].p_SF_m = 0.5 * side * normals[i];
  }
  return faces;
}

}  // namespace

static SensorModel readSensorModel(const yaml::Field& root);
SensorModel loadSensorModel(const std::string& path) { return yaml::readWhole(yaml::loadFile(path), readSensorModel); }
SensorModel parseSensorModel(const std::string& yaml_text, const std::string& source) {
  return yaml::readWhole(yaml::loadString(yaml_text, source), readSensorModel);
}

static SensorModel readSensorModel(const yaml::Field& root) {
  SensorModel m;
  m.cube_side_m = root["cube_side_m"].asPositive();
  m.patch_thickness_m = root["patch_thickness_m"].asNonNegative();
  m.sphere_patch_radius_m = root["patches"]["sphere_radius_m"].asPositive();
  m.ellipsoid_patch_semi_axes_m = root["patches"]["ellipsoid_semi_axes_m"].asVector(3);
  for (int i = 0; i < 3; ++i) {
    if (!(m.ellipsoid_patch_semi_axes_m[i] > 0.0)) {
      throw InputError(root["patches"]["ellipsoid_semi_axes_m"][i].path, "must be > 0");
    }
  }
  m.flange_face = root["flange_face"].asInt();
  if (m.flange_face < 1 || m.flange_face > kFaces) {
    throw InputError(root["flange_face"].path, "must be a face 1..6, got " + showValue(m.flange_face));
  }
  const yaml::Field g = root["gauge"];
  const double cpN = g["counts_per_N"].asPositive(), cpNm = g["counts_per_Nm"].asPositive();
  const double self = g["self_coupling"].asNonNegative(), cross = g["cross_talk"].asNonNegative();
  m.noise_counts = g["noise_counts"].asNonNegative();
  const double offsetMax = g["offset_counts_max"].asNonNegative();
  const double fsF = root["full_scale"]["force_N"].asPositive();
  const double fsT = root["full_scale"]["torque_Nm"].asPositive();
  m.full_scale << fsF, fsF, fsF, fsT, fsT, fsT;
  m.reference_noise_N = root["reference"]["noise_N"].asNonNegative();
  m.reference_noise_Nm = root["reference"]["noise_Nm"].asNonNegative();
  const int seed = root["seed"].asInt();
  m.faces = cubeFaces(m.cube_side_m);

  // B: per face a mixing of the six wrench components into six gauges (self coupling), and
  // smaller random blocks from every other face's wrench (cross-talk).
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6d gain;
  gain << cpN, cpN, cpN, cpNm, cpNm, cpNm;
  m.B.resize(kAxes, kAxes);
  for (int i = 0; i < kFaces; ++i) {
    for (int k = 0; k < kFaces; ++k) {
      Eigen::Matrix<double, 6, 6> block;
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) block(r, c) = (i == k ? (r == c ? 1.0 : 0.0) + self * u(rng) : cross * u(rng));
      }
      // Gauges read counts; columns scale with the unit of the wrench component.
      m.B.block<6, 6>(6 * i, 6 * k) = block * gain.asDiagonal();
    }
  }
  m.offset.resize(kAxes);
  for (int i = 0; i < kAxes; ++i) m.offset[i] = offsetMax * u(rng);
  return m;
}

Surface patchSurface(const SensorModel& model, int face, PatchShape shape) {
  Surface s;
  if (shape == PatchShape::Cube) {
    s.shape = Plane{Eigen::Vector3d::UnitZ(), model.patch_thickness_m};
    return s;
  }
  if (shape == PatchShape::Sphere) {
    s.shape = Sphere{model.sphere_patch_radius_m};
  } else {
    s.shape = Ellipsoid::fromSemiAxes(model.ellipsoid_patch_semi_axes_m);
  }
  // The body-centred shape seen from face F: X_FB = X_BF^-1.
  const Pose& X_BF = model.faces[face - 1];
  s.rotation = X_BF.R_SF.transpose();
  s.center_m = -X_BF.R_SF.transpose() * X_BF.p_SF_m;
  return s;
}

Eigen::VectorXd gaugeReadings(const SensorModel& model, const Eigen::VectorXd& w, std::mt19937_64* rng) {
  Eigen::VectorXd s = model.B * w + model.offset;
  if (rng && model.noise_counts > 0.0) {
    std::normal_distribution<double> n(0.0, model.noise_counts);
    for (int i = 0; i < s.size(); ++i) s[i] += n(*rng);
  }
  return s;
}

Vector6d transformWrench(const Pose& X_OA, const Pose& X_OB, const Vector6d& w_A) {
  const Eigen::Vector3d f_O = X_OA.R_SF * w_A.head<3>();
  const Eigen::Vector3d m_O = X_OA.R_SF * w_A.tail<3>() + X_OA.p_SF_m.cross(f_O);
  Vector6d w_B;
  w_B.head<3>() = X_OB.R_SF.transpose() * f_O;
  w_B.tail<3>() = X_OB.R_SF.transpose() * (m_O - X_OB.p_SF_m.cross(f_O));
  return w_B;
}

static Nano17Model readNano17Model(const yaml::Field& root);
Nano17Model loadNano17Model(const std::string& path) { return yaml::readWhole(yaml::loadFile(path), readNano17Model); }
Nano17Model parseNano17Model(const std::string& yaml_text, const std::string& source) {
  return yaml::readWhole(yaml::loadString(yaml_text, source), readNano17Model);
}

static Nano17Model readNano17Model(const yaml::Field& root) {
  Nano17Model m;
  const double fxy = root["range"]["force_xy_N"].asPositive(), fz = root["range"]["force_z_N"].asPositive();
  const double t = root["range"]["torque_Nm"].asPositive();
  m.range << fxy, fxy, fz, t, t, t;
  const double rf = root["resolution"]["force_N"].asPositive(), rt = root["resolution"]["torque_Nm"].asPositive();
  m.resolution << rf, rf, rf, rt, rt, rt;
  m.patch_height_m = root["patch_height_m"].asPositive();
  return m;
}

Vector6d nano17Reading(const Nano17Model& model, const Vector6d& w, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector6d out;
  for (int i = 0; i < 6; ++i) {
    const double noisy = w[i] + model.resolution[i] * n(rng);
    out[i] = model.resolution[i] * std::round(noisy / model.resolution[i]);
  }
  return out;
}

}  // namespace bioaware::ftsense
