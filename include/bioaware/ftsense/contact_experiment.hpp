// The contact experiment of thesis fig. 6.21: a flat 46x46 mm patch touched by a fingertip at
// 8 points on a 26x26 mm square and at the centre, on an ATI Nano17 and on the sensorized object.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "bioaware/ftsense/calibration.hpp"
#include "bioaware/ftsense/sensor_model.hpp"

namespace bioaware::ftsense {

/// The nine touched points (x, y in the patch plane, m): corners and edge midpoints of the
/// square of side `square_m` (26 mm in the thesis), then its centre.
std::vector<Eigen::Vector2d> fig621Points(double square_m = 0.026);

/// A fingertip press: normal force uniform in [min, max] N, a tangential part up to
/// friction_ratio of it in a random direction, a torsional moment K uniform in +-max_torsion.
struct FingertipPress {
  double min_normal_N = 1.0, max_normal_N = 4.0;  ///< light touch (assumed)
  double friction_ratio = 0.3;                    ///< inside a fingertip friction cone (mu ~ 0.5-1)
  double max_torsion_Nm = 5e-4;                   ///< soft-finger torsion (assumed)
};

struct Touch {
  Eigen::Vector3d target, estimate;  ///< in the patch frame, m (estimate NaN without contact)
  bool contact = false;
  double error_m = 0.0;
};

struct ContactExperiment {
  std::vector<Touch> touches;
  double mean_error_m = 0.0, max_error_m = 0.0;
  int missed = 0;  ///< touches without a detected contact
};

/// The wrench on `face` (its frame) as the object reads it: the 36 gauges (noisy when rng is
/// set) of the object held by flange 2, through the calibration `cal`.
Vector6d readFaceWrench(const SensorModel& model, const Calibration& cal, int face, const Vector6d& w_face,
                        std::mt19937_64* rng);

/// (a) the patch on a Nano17: plane z = patch_height above the sensor origin.
ContactExperiment runNano17Experiment(const Nano17Model& nano, int touches_per_point, const FingertipPress& press,
                                      std::mt19937_64& rng);

/// (b) the patch on face `face` of the sensorized object held by flange 2 on the flange face:
/// the face wrench estimated with `cal` from the 36 noisy gauges, the plane z = patch thickness.
ContactExperiment runSensorizedObjectExperiment(const SensorModel& model, const Calibration& cal, int face,
                                                int touches_per_point, const FingertipPress& press,
                                                std::mt19937_64& rng);

}  // namespace bioaware::ftsense
