// Gauge voltages to wrenches through an ATI calibration, the unloaded bias taken from the first
// samples, with the count of samples beyond the transducer's rated load; their CSV.
#include <cmath>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/ftsense/ati_calibration.hpp"

namespace bioaware::ftsense {

AtiEvaluation evaluateAtiGauges(const AtiCalibration& cal, const Eigen::MatrixXd& volts, int bias_samples) {
  if (bias_samples < 0 || bias_samples > volts.rows()) {
    throw InputError("bias_samples", "must be in 0.." + std::to_string(volts.rows()) + " (the samples given), got " +
                                         showValue(bias_samples));
  }
  AtiEvaluation e;
  e.bias_samples = bias_samples;
  e.bias_V = Eigen::VectorXd::Zero(cal.gauges);
  if (bias_samples > 0) e.bias_V = volts.topRows(bias_samples).colwise().mean().transpose();
  e.wrenches.resize(volts.rows(), 6);
  for (Eigen::Index k = 0; k < volts.rows(); ++k) {
    const Vector6d w = wrenchFromGauges(cal, volts.row(k).transpose(), e.bias_V);
    bool over = false;
    for (int a = 0; a < 6; ++a) over |= cal.max_load[a] > 0.0 && std::abs(w[a]) > cal.max_load[a];
    e.over_range += over;
    e.wrenches.row(k) = w.transpose();
  }
  return e;
}

const std::vector<std::string>& atiWrenchColumns() {
  static const std::vector<std::string> columns = {"fx_N", "fy_N", "fz_N", "tx_Nm", "ty_Nm", "tz_Nm"};
  return columns;
}

void writeAtiWrenches(const AtiEvaluation& e, const std::string& path) {
  CsvWriter out(path, atiWrenchColumns(), 100);
  for (Eigen::Index k = 0; k < e.wrenches.rows(); ++k) {
    const auto w = e.wrenches.row(k);
    out.row({w[0], w[1], w[2], w[3], w[4], w[5]});
  }
  out.flush();
}

}  // namespace bioaware::ftsense
