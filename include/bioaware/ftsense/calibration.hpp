// Calibration of the 36-axis sensorized object by least squares (thesis 6.1): face by face
// (6.1)-(6.3), quasi-global (6.4)-(6.8), global (6.9)-(6.13), each with optional offset
// estimation, rank/conditioning diagnostics and refusal of datasets that cannot fix C.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "bioaware/ftsense/calibration_data.hpp"

namespace bioaware::ftsense {

enum class CalibrationMethod { FaceByFace, QuasiGlobal, Global };
const char* methodName(CalibrationMethod m);  ///< "face-by-face", "quasi-global", "global"
/// Parses a method name; throws InputError(field, ...) listing the three names.
CalibrationMethod parseMethod(const std::string& name, const std::string& field);

struct CalibrationOptions {
  CalibrationMethod method = CalibrationMethod::Global;
  bool estimate_offsets = true;  ///< fit W = C s + b (b absorbs the gauge offsets) instead of W = C s
  int flange_face = 6;           ///< quasi-global: the face flange 1 covers (its rows are zero)
};

/// What the least squares saw: per solved block, the rank and condition of the gauge data.
struct CalibrationDiagnostics {
  int samples = 0;
  std::vector<int> samples_per_face;   ///< samples in which each face was loaded (6)
  int gauge_rank = 0, unknowns = 0;    ///< worst block: numerical rank of [S; 1] and columns fitted
  double condition = 0.0;              ///< worst block: sigma_max / sigma_min of the row-scaled [S; 1]
  Eigen::VectorXd singular_values;     ///< of the largest block's row-scaled [S; 1]
  std::vector<std::string> notes;      ///< warnings that do not stop the calibration
};

/// W_est = C s + bias; C is 36x36 (face by face: block diagonal; quasi-global: the flange
/// face's six rows zero, the method cannot estimate that wrench).
struct Calibration {
  CalibrationMethod method = CalibrationMethod::Global;
  Eigen::MatrixXd C;      ///< 36x36, (N | N·m) per count
  Eigen::VectorXd bias;   ///< 36, N | N·m (zero without offset estimation)
  Vector6d full_scale;    ///< per-axis full scale used for the % figures
  int flange_face = 6;
  double fit_rms_percent_fs = 0.0;  ///< rms of the fit residual over the fitted rows, % FS
  CalibrationDiagnostics diagnostics;
};

/// Least squares C = W S^+ as the method defines; throws InputError("data", ...) saying which
/// excitation is missing when the dataset cannot determine the matrix.
Calibration calibrate(const CalibrationDataset& data, const CalibrationOptions& options,
                      const Vector6d& full_scale);

/// Estimated 36 face wrenches from 36 gauge readings.
Eigen::VectorXd estimateWrenches(const Calibration& cal, const Eigen::VectorXd& s);

/// Per-face (rows 1..6) per-axis (fx..tz) rms error of C s + b - W, % of full scale.
struct Evaluation {
  Eigen::Matrix<double, 6, 6> rms_percent_fs;
  double overall_rms_percent_fs = 0.0;
};
Evaluation evaluate(const Calibration& cal, const CalibrationDataset& data);
/// Same, only over the faces listed (1-based), e.g. the loaded faces 1..5 of the thesis.
double overallRmsPercentFs(const Evaluation& e, const std::vector<int>& faces);

void saveCalibration(const Calibration& cal, const std::string& path);
Calibration loadCalibration(const std::string& path);

}  // namespace bioaware::ftsense
