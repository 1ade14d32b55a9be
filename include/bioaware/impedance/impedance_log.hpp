// One sampled measurement of a VSA (the log format of `bioaware impedance observe`) and the
// checked reading and writing of such logs as CSV.
#pragma once

#include <string>
#include <vector>

namespace bioaware::impedance {

/// One sample of the sensors of (3.10), SI units. tau_spring_Nm is the torque sensor between
/// motor and link (Sigma); tau1/tau2 the motor torques; tau_ext the external torque on the link.
struct ImpedanceSample {
  double t_s = 0.0;
  double q_rad = 0.0;
  double theta1_rad = 0.0;
  double theta2_rad = 0.0;
  double tau1_Nm = 0.0;
  double tau2_Nm = 0.0;
  double tau_spring_Nm = 0.0;
  double tau_ext_Nm = 0.0;
};

/// The log columns, in the order written by writeImpedanceLog.
const std::vector<std::string>& impedanceLogColumns();

/// Reads a log CSV (header required, any column order, extra columns ignored). An empty
/// sensor cell is a gap, read as NaN (what CsvWriter writes for a sensor that delivered
/// nothing; the observers skip such a sample holding their state). Throws InputError naming
/// the file and line for a missing column, an empty t_s, text that is no finite number, time
/// not strictly increasing, or fewer than 2 rows.
std::vector<ImpedanceSample> readImpedanceLog(const std::string& path);
/// Same from text (tests); `source` names it in messages.
std::vector<ImpedanceSample> parseImpedanceLog(const std::string& text, const std::string& source);
void writeImpedanceLog(const std::string& path, const std::vector<ImpedanceSample>& log);

}  // namespace bioaware::impedance
