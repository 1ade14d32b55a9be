// Maximum-likelihood fits of the psychometric function (psychometric.hpp) to pooled binomial
// data: a grid then NLopt, the deviance, parametric-bootstrap 95 % intervals, the bootstrap
// goodness-of-fit p-value, the JND and the Weber fraction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bioaware/core/json.hpp"
#include "bioaware/psychophysics/psychometric.hpp"

namespace bioaware {
class CsvTable;
}

namespace bioaware::psychophysics {

/// One stimulus level: n_correct of n_total trials answered correctly (or "yes").
struct StimulusLevel {
  double stimulus = 0.0;
  std::size_t n_correct = 0;
  std::size_t n_total = 0;
};

/// Rows with the same stimulus pooled (trial-level data, n_total = 1 per row), in increasing
/// stimulus order; rows with n_total = 0 dropped.
std::vector<StimulusLevel> poolLevels(const std::vector<StimulusLevel>& rows);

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
  profile,    ///< profile likelihood: {theta_j : 2 (min ln L - ...) <= chi2_1(level)} (the default)
  bootstrap,  ///< percentiles of the parametric bootstrap's refits
};

struct FitOptions {
  IntervalKind intervals = IntervalKind::profile;
  int bootstrap_samples = 999;  ///< parametric bootstrap samples (0: no gof_p, no bootstrap intervals)
  std::uint64_t seed = 1;       ///< seed of the bootstrap
  double ci_level = 0.95;
  double jnd_pc = 0.75;         ///< performance level of the JND: Psi(jnd) = jnd_pc
};

struct ParameterInterval {
  double lo = 0.0, hi = 0.0;
};

struct ParameterIntervals {
  ParameterInterval threshold, width, lapse;
};

struct PsychometricFit {
  PsychometricModel model;
  PsychometricParams params;  ///< ML estimate (threshold and width in ln x for weibull/logn)
  double guess = 0.0;         ///< the effective guess rate gamma (guessOf)
  double deviance = 0.0;
  double jnd = 0.0;           ///< the stimulus with Psi = jnd_pc (NaN if Psi never reaches it)
  double jnd_pc = 0.75;
  /// The reported intervals: profile_ci or bootstrap_ci as FitOptions::intervals says.
  ParameterInterval threshold_ci, width_ci, lapse_ci;
  /// Profile-likelihood intervals: where the deviance of the best fit with that parameter
  /// held rises by chi2_1(level) (3.841 at 95 %); a box border when it never does.
  ParameterIntervals profile_ci;
  /// Percentile intervals of the parametric bootstrap (samples drawn from the fitted Psi).
  ParameterIntervals bootstrap_ci;
  /// Bootstrap percentile intervals of the guess rate and of the JND.
  ParameterInterval guess_ci, jnd_ci;
  /// (1 + #{D* >= D}) / (B + 1): D* the deviance of each bootstrap sample against its own refit.
  double gof_p = 0.0;
  int bootstrap_samples = 0;
  std::vector<StimulusLevel> levels;
};

/// The ML fit with its intervals (profile likelihood and bootstrap) and goodness of fit.
/// Needs >= 3 levels.
PsychometricFit fitPsychometric(const PsychometricModel& model, const std::vector<StimulusLevel>& levels,
                                const FitOptions& options = {});

/// The CLI's shape: {"threshold","width","lapse","guess","deviance","ci95":{"threshold":[lo,hi],
/// "width":[lo,hi],"lapse":[lo,hi]},"gof_p","jnd","levels":[{"stimulus","n_correct","n_total",
/// "psi"}]}; NaN (no bootstrap, a JND never reached) as null.
Json fitToJson(const PsychometricFit& fit);

}  // namespace bioaware::psychophysics
