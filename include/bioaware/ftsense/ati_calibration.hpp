// ATI DAQ F/T calibration files (FTxxxxx.cal, the XML shipped with every transducer): the
// gauge-to-wrench matrix, its units and built-in tool transform read into SI, and its use.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "bioaware/ftsense/sensor_model.hpp"

namespace bioaware::ftsense {

/// Rows are Fx Fy Fz Tx Ty Tz; columns the strain gauges (6 on every ATI DAQ transducer).
using AtiMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// One calibration of a .cal file, in SI: W = matrix (v - bias), W in N and N·m, v in V.
struct AtiCalibration {
  std::string source;                         ///< the file, for messages
  std::string serial, body_style, family;     ///< <FTSensor Serial BodyStyle Family>
  std::string part_number, cal_date;          ///< <Calibration PartNumber CalDate>
  std::string force_units, torque_units, dist_units, angle_units;  ///< as the file writes them
  int gauges = 6;                             ///< NumGages
  /// The <Axis> rows divided by their scale: (N | N·m) per volt, about the transducer's
  /// calibration origin (ATI's "basic matrix"), converted from the file's units.
  AtiMatrix basic;
  /// The <BasicTransform>: Dx Dy Dz [m], Rx Ry Rz [rad], the tool frame ATI ships the sensor with.
  Vector6d tool_transform = Vector6d::Zero();
  /// The working matrix: toolTransformMatrix(tool_transform) * basic, as ATI's library computes
  /// it; the wrench at the tool frame's origin, expressed in the tool frame.
  AtiMatrix matrix;
  /// The file's <UserAxis> rows (SI) when it has them (newer files): ATI's own transformed
  /// matrix, which `matrix` reproduces (empty when absent).
  AtiMatrix user_axis;
  Vector6d max_load = Vector6d::Zero();       ///< rated load per axis, N | N·m (0: not given)
  bool temperature_compensation = false;      ///< BiasSlope/GainSlope present (not applied here)
};

/// ATI's tool transform (ftconfig.c TTM) in SI: for a tool frame T displaced by d = (Dx, Dy,
/// Dz) from the sensor origin and rotated by Rx, then Ry, then Rz about its own axes
/// (R_ST = Rx Ry Rz), the wrench at T's origin in T: f_T = R_ST^T f_S, m_T = R_ST^T (m_S - d x f_S).
Eigen::Matrix<double, 6, 6> toolTransformMatrix(const Vector6d& dxyz_m_rxyz_rad);

/// Reads a .cal file (the first <Calibration> of the <FTSensor>). Throws InputError naming the
/// file and the element or attribute (unknown units, a row with the wrong count of values, a
/// missing axis, a number that is not finite).
AtiCalibration loadAtiCalibration(const std::string& path);
/// Same from XML text; `source` names it in messages.
AtiCalibration parseAtiCalibration(const std::string& xml, const std::string& source);
/// True when the file starts (after blanks) with '<': an XML .cal rather than a YAML calibration.
bool looksLikeAtiCalibration(const std::string& path);

/// The wrench (N, N·m) of one sample of gauge voltages `volts` minus the unloaded `bias` (V).
/// Sizes must be cal.gauges (Eigen asserts); allocates nothing.
Vector6d wrenchFromGauges(const AtiCalibration& cal, const Eigen::VectorXd& volts, const Eigen::VectorXd& bias);

/// The wrenches of a run of gauge voltages (`ftsense evaluate --gauges`).
struct AtiEvaluation {
  int bias_samples = 0;     ///< the first samples whose mean was taken as the unloaded bias
  Eigen::VectorXd bias_V;   ///< gauges: that mean (zero without bias samples)
  Eigen::Matrix<double, Eigen::Dynamic, 6> wrenches;  ///< samples x 6: fx_N fy_N fz_N tx_Nm ty_Nm tz_Nm
  int over_range = 0;       ///< samples with an axis beyond its rated load
};
/// Every row of `volts` (samples x cal.gauges, V) through the calibration, less the mean of
/// the first `bias_samples` rows. Throws InputError("bias_samples", ...) outside 0..rows.
AtiEvaluation evaluateAtiGauges(const AtiCalibration& cal, const Eigen::MatrixXd& volts, int bias_samples);
/// "fx_N" .. "tz_Nm": the columns of the wrench CSV.
const std::vector<std::string>& atiWrenchColumns();
/// The wrenches as CSV with atiWrenchColumns(); throws InputError naming the path if unwritable.
void writeAtiWrenches(const AtiEvaluation& evaluation, const std::string& path);

/// Gauge voltages per sample (rows) from a CSV with columns g1_V .. gN_V; throws InputError
/// naming the file, line and column.
Eigen::MatrixXd readGaugeVoltages(const std::string& path, int gauges);
Eigen::MatrixXd parseGaugeVoltages(const std::string& text, const std::string& source, int gauges);
/// "g1_V" .. "gN_V".
std::vector<std::string> gaugeVoltageColumns(int gauges);

}  // namespace bioaware::ftsense
