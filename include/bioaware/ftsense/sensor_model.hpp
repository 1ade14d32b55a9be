// The 36-axis sensorized object (thesis fig. 6.1) as a model: six faces of six strain gauges,
// a 36x36 gauge response with cross-talk between faces, offsets and noise; and the ATI Nano17.
#pragma once

#include <Eigen/Core>
#include <array>
#include <random>
#include <string>

#include "bioaware/ftsense/surface.hpp"

namespace bioaware::ftsense {

using Vector6d = Eigen::Matrix<double, 6, 1>;
constexpr int kFaces = 6;
constexpr int kAxes = 36;  ///< 6 faces x 6 wrench components = 36 gauges

/// Immutable model of the sensorized object. The 36-vector w stacks the wrench on each face
/// [f (N); tau (N·m)] expressed in that face's frame at its centre; the gauges read
/// s = B w + offset + noise (counts).
struct SensorModel {
  double cube_side_m = 0.046;
  double patch_thickness_m = 0.002;
  int flange_face = 6;                ///< 1-based
  Eigen::MatrixXd B;                  ///< 36x36 gauge response, counts per N | N·m
  Eigen::VectorXd offset;             ///< 36 gauge offsets, counts
  double noise_counts = 2.0;          ///< rms per gauge
  Vector6d full_scale;                ///< per-axis full scale of a face: N, N, N, N·m, N·m, N·m
  double reference_noise_N = 0.0, reference_noise_Nm = 0.0;  ///< the rig's ATI Delta
  std::array<Pose, kFaces> faces;     ///< frame of face i in the body frame (z out of the face)
  double sphere_patch_radius_m = 0.045;                    ///< fig. 6.2 sphere, centred on the body
  Eigen::Vector3d ellipsoid_patch_semi_axes_m{0.042, 0.045, 0.052};  ///< fig. 6.2 ellipsoid, body axes
};

/// The patches of fig. 6.2 that give the object its shape.
enum class PatchShape { Cube, Sphere, Ellipsoid };

/// The surface of the patch on `face` (1..6) expressed in that face's frame -- the frame its
/// wrench is measured in: the flat patch z = patch_thickness (cube), or the body-centred
/// sphere or ellipsoid seen from the face.
Surface patchSurface(const SensorModel& model, int face, PatchShape shape);

/// Reads models/sensors/sensorized_object.yaml (checked fields) and draws B and the offsets
/// from its seed.
SensorModel loadSensorModel(const std::string& path);

/// Default model file in the source tree.
std::string defaultSensorModelPath();

/// s = B w + offset + noise (noise_counts rms, Gaussian; noise-free when rng is null).
Eigen::VectorXd gaugeReadings(const SensorModel& model, const Eigen::VectorXd& w, std::mt19937_64* rng);

/// Wrench (f, tau at the origin of frame A, in A) re-expressed in frame B (at B's origin);
/// X_OA, X_OB are the poses of A and B in a common frame O.
Vector6d transformWrench(const Pose& X_OA, const Pose& X_OB, const Vector6d& w_A);

/// The ATI Nano17 carrying a flat patch (models/sensors/ati_nano17.yaml).
struct Nano17Model {
  Vector6d range;       ///< per-axis range, N and N·m
  Vector6d resolution;  ///< per-axis resolution, used as the rms noise
  double patch_height_m = 0.01;
};
Nano17Model loadNano17Model(const std::string& path);
/// True wrench + Gaussian noise of `resolution` rms, rounded to the resolution.
Vector6d nano17Reading(const Nano17Model& model, const Vector6d& w, std::mt19937_64& rng);

}  // namespace bioaware::ftsense
