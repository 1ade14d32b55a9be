// What `impedance observe` checks before trusting an estimate: a log's sample time and angle
// units, and estimates that cannot be physical (negative or undefined stiffness or inertia).
#pragma once

#include <string>
#include <vector>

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

/// Findings on a log and its estimates: sentences for stderr and the JSON "warnings" list.
struct Plausibility {
  std::vector<std::string> warnings;
  bool certainly_wrong = false;  ///< the estimates cannot describe a physical VSA
  std::string wrong_reason;      ///< why, when certainly_wrong
};

/// Checks the median sample time `sample_time_s` and the link and link-motor angles q_rad,
/// theta1_rad of `log` (gaps ignored; theta2 may turn many times, as AwAS's screw motor does).
/// Adds to `out`.
void checkLog(const std::vector<ImpedanceSample>& log, double sample_time_s, Plausibility& out);

/// Checks the estimates' second half: the fraction with stiffness or inertia NaN or <= 0.
/// Adds to `out`; `fraction_bad` (optional) receives {stiffness, inertia} fractions.
void checkEstimates(const EstimateSeries& series, Plausibility& out, double* fraction_bad = nullptr);

}  // namespace bioaware::impedance
