// Checked reading of VSA logs: every error names the file, the line and the column.
#include "bioaware/impedance/impedance_log.hpp"

#include <limits>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"

namespace bioaware::impedance {
namespace {

constexpr double kGap = std::numeric_limits<double>::quiet_NaN();

std::vector<ImpedanceSample> fromTable(const CsvTable& table) {
  const auto& cols = impedanceLogColumns();
  std::vector<std::size_t> idx;
  for (const auto& c : cols) idx.push_back(table.column(c));  // throws "missing column"
  if (table.rows() < 2) {
    throw InputError(table.source(), "at least 2 data rows are needed, got " + std::to_string(table.rows()));
  }
  std::vector<ImpedanceSample> log(table.rows());
  for (std::size_t r = 0; r < table.rows(); ++r) {
    double v[8];
    v[0] = table.number(r, idx[0]);  // a writer always has the time: throws naming line and column
    // An empty sensor cell is a gap (the writer's NaN: a sensor that gave nothing); the
    // observers skip such samples holding their state. Any other text must be a finite number.
    for (std::size_t c = 1; c < 8; ++c) v[c] = table.isEmpty(r, idx[c]) ? kGap : table.number(r, idx[c]);
    log[r] = {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
    if (r > 0 && !(log[r].t_s > log[r - 1].t_s)) {
      throw InputError(table.source() + ":" + std::to_string(table.line(r)),
                       "column 't_s': time must increase strictly, got " + showValue(log[r].t_s) +
                           " after " + showValue(log[r - 1].t_s));
    }
  }
  return log;
}

}  // namespace

const std::vector<std::string>& impedanceLogColumns() {
  static const std::vector<std::string> cols = {"t_s",     "q_rad",   "theta1_rad",    "theta2_rad",
                                                "tau1_Nm", "tau2_Nm", "tau_spring_Nm", "tau_ext_Nm"};
  return cols;
}

std::vector<ImpedanceSample> readImpedanceLog(const std::string& path) {
  return fromTable(CsvTable::read(path));
}

std::vector<ImpedanceSample> parseImpedanceLog(const std::string& text, const std::string& source) {
  return fromTable(CsvTable::parse(text, source));
}

void writeImpedanceLog(const std::string& path, const std::vector<ImpedanceSample>& log) {
  CsvWriter w(path, impedanceLogColumns(), 1000);
  for (const auto& s : log) {
    w.row({s.t_s, s.q_rad, s.theta1_rad, s.theta2_rad, s.tau1_Nm, s.tau2_Nm, s.tau_spring_Nm, s.tau_ext_Nm});
  }
  w.flush();
}

}  // namespace bioaware::impedance
