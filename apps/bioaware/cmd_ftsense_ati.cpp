// `bioaware ftsense evaluate --calibration FTxxxxx.cal --gauges G.csv`: the wrenches (N, N·m) of
// gauge voltages through an ATI DAQ F/T calibration file, its matrix, units and tool transform.
#include <cmath>
#include <memory>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/ftsense/ati_calibration.hpp"
#include "cmd_ftsense.hpp"

namespace bioaware::cli {

Json evaluateAtiCalibration(const std::string& cal_path, const AtiEvaluateOptions& o) {
  const ftsense::AtiCalibration cal = ftsense::loadAtiCalibration(cal_path);
  const Eigen::MatrixXd volts = ftsense::readGaugeVoltages(o.gauges, cal.gauges);
  if (o.bias_samples < 0 || o.bias_samples > volts.rows())
    throw InputError("--bias-samples", "must be in 0.." + std::to_string(volts.rows()) + " (the samples of " +
                                           showValue(o.gauges) + "), got " + showValue(o.bias_samples));
  Eigen::VectorXd bias = Eigen::VectorXd::Zero(cal.gauges);
  if (o.bias_samples > 0) bias = volts.topRows(o.bias_samples).colwise().mean().transpose();

  static const std::vector<std::string> columns = {"fx_N", "fy_N", "fz_N", "tx_Nm", "ty_Nm", "tz_Nm"};
  std::unique_ptr<CsvWriter> out;
  if (!o.out.empty()) out = std::make_unique<CsvWriter>(o.out, columns, 100);
  Json wrenches = Json::array();
  int over_range = 0;
  for (Eigen::Index k = 0; k < volts.rows(); ++k) {
    const ftsense::Vector6d w = ftsense::wrenchFromGauges(cal, volts.row(k).transpose(), bias);
    bool over = false;
    for (int a = 0; a < 6; ++a) over |= cal.max_load[a] > 0.0 && std::abs(w[a]) > cal.max_load[a];
    over_range += over;
    wrenches.push_back(toJson(w));
    if (out) out->row({w[0], w[1], w[2], w[3], w[4], w[5]});
  }
  if (out) out->flush();
  const ftsense::Vector6d& t = cal.tool_transform;
  Json calibration{{"format", "ati"},
                   {"serial", cal.serial},
                   {"body_style", cal.body_style},
                   {"part_number", cal.part_number},
                   {"cal_date", cal.cal_date},
                   {"file_units", {{"force", cal.force_units}, {"torque", cal.torque_units},
                                   {"distance", cal.dist_units}, {"angle", cal.angle_units}}},
                   {"gauges", cal.gauges},
                   {"tool_transform", {{"dx_m", t[0]}, {"dy_m", t[1]}, {"dz_m", t[2]},
                                       {"rx_rad", t[3]}, {"ry_rad", t[4]}, {"rz_rad", t[5]}}},
                   {"max_load", {{"fx_N", cal.max_load[0]}, {"fy_N", cal.max_load[1]}, {"fz_N", cal.max_load[2]},
                                 {"tx_Nm", cal.max_load[3]}, {"ty_Nm", cal.max_load[4]}, {"tz_Nm", cal.max_load[5]}}},
                   {"matrix_N_Nm_per_V", matrixToJson(cal.matrix)},
                   {"temperature_compensation", cal.temperature_compensation ? "in the file, not applied" : "none"}};
  Json result{{"calibration", calibration},
              {"samples", volts.rows()},
              {"bias_samples", o.bias_samples},
              {"bias_V", toJson(bias)},
              {"columns", columns},
              {"wrenches", wrenches},
              {"over_range", over_range}};
  if (!o.out.empty()) result["out"] = o.out;
  return result;
}

}  // namespace bioaware::cli
