// What `impedance observe` checks before trusting an estimate: a log's sample time and angle
// units, and estimates that cannot be physical (negative, undefined, or far from what the actuator can be).
#pragma once

#include <string>
#include <vector>

#include "bioaware/core/limits.hpp"
#include "bioaware/impedance/evaluation.hpp"

namespace bioaware::impedance {

/// The plausible sample times of a VSA log, s: the observers need >= 20 Hz to follow a
/// stiffness change (the thesis samples at 1 kHz); below 1 µs no sensor chain runs.
inline constexpr double kMinSampleTime_s = 1e-6, kMaxSampleTime_s = 0.05;
/// A link or motor angle beyond two turns, rad: the numbers are most likely degrees.
inline constexpr double kMaxPlausibleAngle_rad = 4.0 * 3.14159265358979323846;
/// Estimates are judged over the log's second half (the first holds the observers' start-up):
/// undefined or non-positive stiffness or inertia over more than kWarnFraction of it is a
/// warning; over more than kWrongFraction the result is certainly wrong.
inline constexpr double kWarnFraction = 0.5, kWrongFraction = 0.9;
/// "Far outside" a range: below lo / kFarFactor or above hi * kFarFactor. A factor 3 leaves
/// room for a model's nominal values on a real actuator (and for the thesis's own observer,
/// whose worst figure, fig. 3.7's inertia, is 9 % off) and still catches fig. 3.7's combined
/// observer reading a 2-5 N m/rad spring as 3563 N m/rad.
inline constexpr double kFarFactor = 3.0;
/// The spring's own evidence: the stiffness estimate times the span of the deflection q - th1
/// against the span of the measured spring torque Sigma. A smooth spring's torque changes by
/// its stiffness times the deflection's change, within the factor its nonlinearity makes (3
/// for the cubic springs of (3.37) across their range); beyond this factor the estimate and
/// the torque sensor disagree by an order of magnitude.
inline constexpr double kSpringSpanFactor = 10.0;

/// Findings on a log and its estimates: sentences for stderr and the JSON "warnings" list.
struct Plausibility {
  std::vector<std::string> warnings;
  bool certainly_wrong = false;  ///< the estimates cannot describe a physical VSA
  std::string wrong_reason;      ///< why, when certainly_wrong
};

/// The range each quantity of an actuator takes over a log: from its model (the link
/// stiffness (3.33)/(3.37) at every logged angle, the link's N and I), or from a truth file.
struct EstimateRange {
  std::string source;  ///< whose range, in a warning: "the model 'awas' over this log", "the truth"
  Limits stiffness_Nm_per_rad{0.0, 0.0}, damping_Nms_per_rad{0.0, 0.0}, inertia_kgm2{0.0, 0.0};
};
/// The model's ranges over the finite samples of `log` (an empty log: the model at rest).
EstimateRange modelRange(const VsaModel& model, const std::vector<ImpedanceSample>& log);
/// The truth's ranges (an empty truth: all ranges [0, 0]).
EstimateRange truthRange(const ImpedanceTruth& truth);

/// Checks the median sample time `sample_time_s` and the link and link-motor angles q_rad,
/// theta1_rad of `log` (gaps ignored; theta2 may turn many times, as AwAS's screw motor does).
/// Adds to `out`.
void checkLog(const std::vector<ImpedanceSample>& log, double sample_time_s, Plausibility& out);

/// Checks the estimates' second half: the fraction with stiffness or inertia NaN or <= 0.
/// Adds to `out`; `fraction_bad` (optional) receives {stiffness, inertia} fractions.
void checkEstimates(const EstimateSeries& series, Plausibility& out, double* fraction_bad = nullptr);

/// Checks the final estimate, the one a result reports: a negative damping or a negative
/// stiffness cannot be (a non-positive inertia the EKF already reports as none, NaN), and a
/// quantity far outside a range of `ranges` (kFarFactor) is not the actuator's. Adds to `out`.
void checkFinalEstimate(const ImpedanceEstimate& final_estimate, const std::vector<EstimateRange>& ranges,
                        Plausibility& out);

/// The spring's evidence against the final stiffness (kSpringSpanFactor), when the log
/// measured one: `deflection_span_rad` the span of q - th1, `spring_torque_span_Nm` that of
/// tau_spring_Nm (a zero span, no torque sensor: nothing judged). Adds to `out`.
void checkSpringEvidence(double stiffness_Nm_per_rad, double deflection_span_rad, double spring_torque_span_Nm,
                         Plausibility& out);

}  // namespace bioaware::impedance
