// Plausibility of a VSA log and of the estimates an observer drew from it.
#include "bioaware/impedance/plausibility.hpp"

#include <algorithm>
#include <cmath>

#include "bioaware/core/number_text.hpp"

namespace bioaware::impedance {
namespace {

std::string g(double v) { return significant(v, 3); }

bool invalid(double x) { return !(x > 0.0) || !std::isfinite(x); }

}  // namespace

void checkLog(const std::vector<ImpedanceSample>& log, double T, Plausibility& out) {
  if (T > kMaxSampleTime_s) {
    out.warnings.push_back("the median sample time " + g(T) + " s is implausible for a VSA log (the observers need " +
                           g(1.0 / kMaxSampleTime_s) + " Hz or more): is t_s in milliseconds?");
  } else if (T < kMinSampleTime_s) {
    out.warnings.push_back("the median sample time " + g(T) + " s is implausible (below " + g(kMinSampleTime_s) +
                           " s): is t_s in seconds?");
  }
  struct Column {
    const char* name;
    double ImpedanceSample::*field;
  };
  // The link and the motor that moves it; theta2 may turn many times (AwAS's pretension
  // motor drives a screw: 17.7 rad in its own experiment).
  for (const Column c : {Column{"q_rad", &ImpedanceSample::q_rad}, Column{"theta1_rad", &ImpedanceSample::theta1_rad}}) {
    double largest = 0.0;
    for (const auto& s : log) {
      const double v = s.*(c.field);
      if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
    }
    if (largest > kMaxPlausibleAngle_rad) {
      out.warnings.push_back(std::string(c.name) + " reaches " + g(largest) + ", more than two turns: degrees instead of rad?");
    }
  }
}

void checkEstimates(const EstimateSeries& series, Plausibility& out, double* fraction_bad) {
  const std::size_t n = series.estimates.size(), from = n / 2;
  if (n - from == 0) return;
  std::size_t bad_k = 0, bad_i = 0;
  for (std::size_t i = from; i < n; ++i) {
    bad_k += invalid(series.estimates[i].stiffness_Nm_per_rad) ? 1 : 0;
    bad_i += invalid(series.estimates[i].inertia_kgm2) ? 1 : 0;
  }
  const double fk = double(bad_k) / double(n - from), fi = double(bad_i) / double(n - from);
  if (fraction_bad) fraction_bad[0] = fk, fraction_bad[1] = fi;
  const auto judge = [&](double f, const char* what) {
    if (!(f > kWarnFraction)) return;
    const std::string text = std::string("the ") + what + " estimate is negative, zero or undefined over " + g(100.0 * f) +
                             " % of the log's second half: a wrong motor inertia B1 or damping D1, or sensors in other units?";
    out.warnings.push_back(text);
    if (f > kWrongFraction && !out.certainly_wrong) {
      out.certainly_wrong = true;
      out.wrong_reason = text;
    }
  };
  judge(fk, "stiffness");
  judge(fi, "inertia");
}

}  // namespace bioaware::impedance
