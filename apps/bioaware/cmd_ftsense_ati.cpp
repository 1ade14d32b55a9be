// `bioaware ftsense evaluate --calibration FTxxxxx.cal --gauges G.csv`: the wrenches (N, N·m) of
// gauge voltages through an ATI DAQ F/T calibration file, its matrix, units and tool transform.
#include "args.hpp"
#include "bioaware/ftsense/ati_calibration.hpp"
#include "bioaware/ftsense/json.hpp"
#include "cmd_ftsense.hpp"

namespace bioaware::cli {

Json evaluateAtiCalibration(const std::string& cal_path, const AtiEvaluateOptions& o) {
  const ftsense::AtiCalibration cal = ftsense::loadAtiCalibration(cal_path);
  const Eigen::MatrixXd volts = ftsense::readGaugeVoltages(o.gauges, cal.gauges);
  const ftsense::AtiEvaluation e = asOption("--bias-samples", "bias_samples",
                                            [&] { return ftsense::evaluateAtiGauges(cal, volts, o.bias_samples); });
  if (!o.out.empty()) ftsense::writeAtiWrenches(e, o.out);
  Json result = ftsense::atiEvaluationToJson(e);
  result["calibration"] = ftsense::atiCalibrationToJson(cal);
  if (!o.out.empty()) result["out"] = o.out;
  return result;
}

}  // namespace bioaware::cli
