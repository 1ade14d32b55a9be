// Maximum-likelihood fits of the psychometric function (psychometric.hpp) to pooled binomial
// data: a grid then NLopt, the deviance, parametric-bootstrap 95 % intervals, the bootstrap
// goodness-of-fit p-value, the JND and the Weber fraction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bioaware/psychophysics/intervals.hpp"
#include "bioaware/psychophysics/psychometric.hpp"

namespace bioaware {
class CsvTable;
}

namespace bioaware::psychophysics {

/// One stimulus level: n_correct of n_total trials answered correctly (or "yes").
struct StimulusLevel {
  double stimulus = 0.0;      ///< in the caller's stimulus unit (> 0 for weibull and logn)
  std::size_t n_correct = 0;
  std::size_t n_total = 0;
};

/// The largest trial count of one row or level: 10^12 (a count stays exact in a double, and
/// a sum of counts too).
inline constexpr std::size_t kMaxLevelTrials = 1000000000000ULL;

/// Rows with the same stimulus pooled (trial-level data, n_total = 1 per row), in increasing
/// stimulus order; rows with n_total = 0 dropped.
std::vector<StimulusLevel> poolLevels(const std::vector<StimulusLevel>& rows);

/// The rows checked and pooled as `psychophysics fit` pools a file's: InputError naming
/// `stimulus[i]` (not finite, or <= 0 when `model` uses ln x), `n_total[i]` (> kMaxLevelTrials)
/// or `n_correct[i]` (> n_total), and `levels` when fewer than 3 distinct levels have trials.
std::vector<StimulusLevel> pooledLevels(const std::vector<StimulusLevel>& rows, const PsychometricModel& model);

/// Columns stimulus,n_correct,n_total (others ignored), pooled. InputError names the line and
/// column of a negative or non-integer count, n_correct > n_total, and a non-positive stimulus
/// when `model` uses ln x; and the file when fewer than 3 distinct levels remain.
std::vector<StimulusLevel> stimulusLevels(const CsvTable& table, const PsychometricModel& model);
std::vector<StimulusLevel> readStimulusLevels(const std::string& path, const PsychometricModel& model);

/// The box psignifit 4 sets (setBorders.m), in the sigmoid's stimulus s = x or ln x with
/// spread D = s_max - s_min: threshold in [s_min - D/2, s_max + D/2]; width from the smallest
/// spacing of two levels to 3 D (for width_alpha = 0.05); lapse and guess in [0, 0.5].
struct FitBounds {
  double threshold_lo = 0.0, threshold_hi = 0.0;
  double width_lo = 0.0, width_hi = 0.0;
  double lapse_hi = 0.5, guess_hi = 0.5;
};
/// InputError naming `levels` with fewer than 2 distinct stimuli.
FitBounds fitBounds(const PsychometricModel& model, const std::vector<StimulusLevel>& levels);

/// -2 ln(L / L_saturated) = 2 sum k ln(k / (n Psi)) + (n - k) ln((n - k) / (n (1 - Psi))).
double deviance(const PsychometricModel& model, const PsychometricParams& p, const std::vector<StimulusLevel>& levels);

/// The maximum-likelihood parameters inside `bounds`: the best point of a grid over
/// (threshold, width, lapse[, guess]), refined by NLopt's bounded L-BFGS on the analytic
/// gradient. With `start`, the grid is skipped and the search starts there (bootstrap refits).
PsychometricParams fitMaximumLikelihood(const PsychometricModel& model, const std::vector<StimulusLevel>& levels,
                                        const FitBounds& bounds, const PsychometricParams* start = nullptr);

/// How the reported 95 % intervals of threshold, width and lapse are made.
enum class IntervalKind {
  Profile,    ///< profile likelihood: {theta_j : 2 (min ln L - ...) <= chi2_1(level)} (the default)
  Bootstrap,  ///< percentiles of the parametric bootstrap's refits
};
/// "profile" | "bootstrap" (`--intervals`); InputError(field, ..) else.
IntervalKind parseIntervalKind(const std::string& text, const std::string& field);
std::string toString(IntervalKind kind);

/// The most parametric-bootstrap samples a fit draws (`--bootstrap`'s range).
inline constexpr int kMaxBootstrapSamples = 100000;

struct FitOptions {
  IntervalKind intervals = IntervalKind::Profile;
  int bootstrap_samples = 999;  ///< 0..kMaxBootstrapSamples (0: no gof_p, no bootstrap intervals)
  std::uint64_t seed = 1;       ///< seed of the bootstrap
  double ci_level = 0.95;       ///< of every interval, in (0, 1)
  double jnd_pc = 0.75;         ///< performance level of the JND: Psi(jnd) = jnd_pc, in (0, 1)
  /// A reference stimulus (> 0, the stimulus unit): the fit then gives the Weber fraction
  /// jnd / reference.
  std::optional<double> reference;
};

/// InputError naming the option outside its domain: `ci_level`, `jnd_pc` (each in (0, 1)),
/// `bootstrap_samples` (0..kMaxBootstrapSamples), `reference` (finite, > 0).
void checkFitOptions(const FitOptions& options);

/// The unit of a fit's threshold and width (and of their intervals): the stimulus's own, or
/// its natural logarithm for the sigmoids on ln x (weibull, logn).
enum class ParameterUnit { Stimulus, LnStimulus };
/// "stimulus" | "ln_stimulus", as `psychophysics fit` prints `parameter_unit`.
std::string toString(ParameterUnit unit);
ParameterUnit parameterUnit(Sigmoid s);

/// The reported intervals of threshold, width and lapse (`ci95`).
struct ParameterIntervals {
  Interval threshold, width, lapse;
};

/// A level as fitted: the data and Psi there.
struct FittedLevel {
  double stimulus = 0.0;
  std::size_t n_correct = 0;
  std::size_t n_total = 0;
  double psi = 0.0;  ///< the fitted Psi(stimulus)
};

/// The fit. The fields before `model` are the object `psychophysics fit --json` prints, key by
/// key (NaN as null; weber_fraction only with a reference); those after it are the rest of
/// the computation.
struct PsychometricFit {
  double threshold = 0.0;  ///< m: F(m) = threshold_pc, in parameter_unit (ln x for weibull/logn)
  double width = 1.0;      ///< w = F^-1(1 - alpha) - F^-1(alpha), in parameter_unit
  double lapse = 0.0;      ///< lambda
  double guess = 0.0;      ///< the effective guess rate gamma (guessOf)
  double deviance = 0.0;
  /// The reported intervals at ci_level: profile_ci or bootstrap_ci as FitOptions::intervals
  /// says (threshold and width in parameter_unit).
  ParameterIntervals ci95;
  /// (1 + #{D* >= D}) / (B + 1): D* the deviance of each bootstrap sample against its own
  /// refit; NaN without bootstrap.
  double gof_p = 0.0;
  double jnd = 0.0;  ///< the stimulus with Psi = jnd_pc, in the stimulus unit (NaN if Psi never reaches it)
  std::vector<FittedLevel> levels;
  ParameterUnit parameter_unit = ParameterUnit::Stimulus;
  /// The threshold and its interval as stimuli: e^threshold for weibull and logn, the
  /// threshold itself otherwise (F(threshold_stimulus) = threshold_pc in either case).
  double threshold_stimulus = 0.0;
  Interval threshold_stimulus_ci95;
  /// The JND again under its unit's name, with its bootstrap percentile interval (NaN
  /// without bootstrap).
  double jnd_stimulus = 0.0;
  Interval jnd_stimulus_ci95;
  std::optional<double> weber_fraction;  ///< jnd / FitOptions::reference (no unit)

  PsychometricModel model;
  double jnd_pc = 0.75;
  /// Profile-likelihood intervals: where the deviance of the best fit with that parameter
  /// held rises by chi2_1(level) (3.841 at 95 %); a box border when it never does.
  ParameterIntervals profile_ci;
  /// Percentile intervals of the parametric bootstrap (samples drawn from the fitted Psi).
  ParameterIntervals bootstrap_ci;
  Interval guess_ci;  ///< bootstrap percentile interval of the guess rate
  int bootstrap_samples = 0;

  /// threshold, width, lapse and guess as the psychometric function's parameters.
  PsychometricParams params() const;
};

/// The ML fit with its intervals (profile likelihood and bootstrap), goodness of fit and JND:
/// `psychophysics fit`. InputError naming the field of a model (checkModel) or option outside
/// its domain (`ci_level`, `jnd_pc`, `bootstrap_samples`, `reference`), and `levels` (fewer
/// than 3 distinct stimuli, a count or stimulus pooledLevels refuses).
PsychometricFit fitPsychometric(const PsychometricModel& model, const std::vector<StimulusLevel>& levels,
                                const FitOptions& options = {});

}  // namespace bioaware::psychophysics
