// Plausibility of a VSA log and of the estimates an observer drew from it.
#include "bioaware/impedance/plausibility.hpp"

#include <algorithm>
#include <cmath>

#include "bioaware/core/error.hpp"
#include "bioaware/core/number_text.hpp"

namespace bioaware::impedance {
namespace {

std::string g(double v) { return significant(v, 3); }

bool invalid(double x) { return !(x > 0.0) || !std::isfinite(x); }

/// lo..hi of `range` widened by `v` (a NaN leaves it).
void widen(Limits& range, double v, bool& first) {
  if (!std::isfinite(v)) return;
  if (first) range = {v, v};
  range.lo = std::min(range.lo, v);
  range.hi = std::max(range.hi, v);
  first = false;
}

/// "far outside": not within [lo / kFarFactor, hi * kFarFactor] (a range [0, 0] is unknown).
bool farOutside(double v, const Limits& r) {
  if (!std::isfinite(v) || !(r.hi > 0.0)) return false;
  return v < r.lo / kFarFactor || v > r.hi * kFarFactor;
}

std::string rangeText(const Limits& r, const std::string& unit) {
  return r.lo == r.hi ? g(r.lo) + " " + unit : g(r.lo) + "\xE2\x80\x93" + g(r.hi) + " " + unit;
}

void checkSampleTime(double T, Plausibility& out) {
  if (T > kMaxSampleTime_s) {
    out.warnings.push_back("the median sample time " + g(T) + " s is implausible for a VSA log (the observers need " +
                           g(1.0 / kMaxSampleTime_s) + " Hz or more): is t_s in milliseconds?");
  } else if (T < kMinSampleTime_s) {
    out.warnings.push_back("the median sample time " + g(T) + " s is implausible (below " + g(kMinSampleTime_s) +
                           " s): is t_s in seconds?");
  }
}

void checkAngles(double largest_q, double largest_theta1, Plausibility& out) {
  // The link and the motor that moves it; theta2 may turn many times (AwAS's pretension
  // motor drives a screw: 17.7 rad in its own experiment).
  const std::pair<const char*, double> angles[] = {{"q_rad", largest_q}, {"theta1_rad", largest_theta1}};
  for (const auto& [name, largest] : angles) {
    if (largest > kMaxPlausibleAngle_rad) {
      out.warnings.push_back(std::string(name) + " reaches " + g(largest) + ", more than two turns: degrees instead of rad?");
    }
  }
}

}  // namespace

EstimateRange modelRange(const VsaModel& model, const std::vector<ImpedanceSample>& log) {
  EstimateRange r;
  r.source = "the model " + showValue(model.name) + " over this log";
  bool first = true;
  for (const auto& s : log) widen(r.stiffness_Nm_per_rad, linkStiffness(model, s.q_rad, s.theta1_rad, s.theta2_rad), first);
  if (first) r.stiffness_Nm_per_rad.lo = r.stiffness_Nm_per_rad.hi = linkStiffness(model, 0.0, 0.0, 0.0);
  r.damping_Nms_per_rad = {model.N_N_m_s_per_rad, model.N_N_m_s_per_rad};
  r.inertia_kgm2 = {model.I_kg_m2, model.I_kg_m2};
  return r;
}

EstimateRange truthRange(const ImpedanceTruth& truth) {
  EstimateRange r;
  r.source = "the truth";
  bool fk = true, fd = true, fi = true;
  for (double v : truth.stiffness_Nm_per_rad) widen(r.stiffness_Nm_per_rad, v, fk);
  for (double v : truth.damping_Nms_per_rad) widen(r.damping_Nms_per_rad, v, fd);
  for (double v : truth.inertia_kgm2) widen(r.inertia_kgm2, v, fi);
  return r;
}

void checkLog(const std::vector<ImpedanceSample>& log, double T, Plausibility& out) {
  checkSampleTime(T, out);
  double largest_q = 0.0, largest_th1 = 0.0;
  for (const auto& s : log) {
    if (std::isfinite(s.q_rad)) largest_q = std::max(largest_q, std::abs(s.q_rad));
    if (std::isfinite(s.theta1_rad)) largest_th1 = std::max(largest_th1, std::abs(s.theta1_rad));
  }
  checkAngles(largest_q, largest_th1, out);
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

void checkFinalEstimate(const ImpedanceEstimate& e, const std::vector<EstimateRange>& ranges, Plausibility& out) {
  // (3.10): N q' dissipates and I is a mass; a link spring of these actuators only stiffens
  // (3.33) within its +-45 deg deflection, (3.37) always. The EKF reports I and N only once
  // its 1/I is positive, so a negative inertia never reaches here; its damping N/I can.
  if (e.damping_Nms_per_rad < 0.0) {
    out.warnings.push_back("the final damping estimate " + g(e.damping_Nms_per_rad) +
                           " N m s/rad is negative, which a link's damping cannot be: the EKF (3.25)-(3.27) has not converged");
  }
  if (e.stiffness_Nm_per_rad < 0.0) {
    out.warnings.push_back("the final stiffness estimate " + g(e.stiffness_Nm_per_rad) +
                           " N m/rad is negative, which the actuator's spring cannot be");
  }
  struct Quantity {
    const char* name;
    const char* unit;
    double value;
    Limits EstimateRange::*range;
  };
  const Quantity quantities[] = {
      {"stiffness", "N m/rad", e.stiffness_Nm_per_rad, &EstimateRange::stiffness_Nm_per_rad},
      {"damping", "N m s/rad", e.damping_Nms_per_rad, &EstimateRange::damping_Nms_per_rad},
      {"inertia", "kg m^2", e.inertia_kgm2, &EstimateRange::inertia_kgm2}};
  for (const auto& r : ranges) {
    for (const auto& q : quantities) {
      const Limits& lim = r.*(q.range);
      if (q.value < 0.0 || !farOutside(q.value, lim)) continue;  // a negative value is said above
      const double ratio = q.value > lim.hi ? q.value / lim.hi : lim.lo / q.value;
      out.warnings.push_back("the final " + std::string(q.name) + " estimate " + g(q.value) + " " + q.unit + " is " +
                             g(ratio) + " times " + (q.value > lim.hi ? "above " : "below ") + rangeText(lim, q.unit) +
                             " (" + r.source + "): not this actuator's");
    }
  }
}

void checkSpringEvidence(double K, double deflection_span, double torque_span, Plausibility& out) {
  if (!(torque_span > 0.0) || !(deflection_span > 0.0) || !std::isfinite(K) || !(K > 0.0)) return;
  const double implied = K * deflection_span;
  if (implied > kSpringSpanFactor * torque_span) {
    out.warnings.push_back("the final stiffness estimate " + g(K) + " N m/rad over the deflection's span " +
                           g(deflection_span) + " rad means " + g(implied) + " N m of spring torque, " +
                           g(implied / torque_span) + " times the " + g(torque_span) +
                           " N m tau_spring_Nm spans: the estimate and the torque sensor disagree");
  }
}

}  // namespace bioaware::impedance
