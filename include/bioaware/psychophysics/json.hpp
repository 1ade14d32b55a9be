// The JSON form of the psychophysics results, as `bioaware psychophysics ... --json` prints
// them: every key is the name of the C++ field it holds (NaN and an absent optional as null).
#pragma once

#include "bioaware/core/json.hpp"
#include "bioaware/psychophysics/adaptive.hpp"
#include "bioaware/psychophysics/intervals.hpp"
#include "bioaware/psychophysics/pairwise.hpp"
#include "bioaware/psychophysics/psychometric_fit.hpp"
#include "bioaware/psychophysics/ranking.hpp"
#include "bioaware/psychophysics/simulation.hpp"

namespace bioaware::psychophysics {

/// {"lower", "upper"}: the object `psychophysics ci` prints.
Json toJson(const Interval& interval);
/// [lower, upper]: an interval inside a result (wald_95, ci95, ...), null bounds when NaN.
Json intervalPair(const Interval& interval);

/// {"n", "correct", "mean_correct", "wald_95", "wilson_95"}.
Json toJson(const ProportionEstimate& estimate);
/// The estimate's keys and "ci95".
Json toJson(const ComparisonResult& comparison);
/// {"comparisons": {"SS1": {...}, ...} (the specimens with answers), "ci_method"}.
Json toJson(const PairwiseAnalysis& analysis);

/// {"confusion": [[5 x 5]], "relative_accuracy": [5], "total_accuracy", "rankings",
///  "relative_accuracy_wald_95": [[lower, upper] | null x 5], "total_accuracy_wald_95",
///  "relative_accuracy_ci95", "total_accuracy_ci95", "ci_method"}.
Json toJson(const RankingResult& result);

/// {"threshold", "width", "lapse", "guess", "deviance", "ci95": {"threshold", "width",
///  "lapse"}, "gof_p", "jnd", "levels": [{"stimulus", "n_correct", "n_total", "psi"}],
///  "parameter_unit", "threshold_stimulus", "threshold_stimulus_ci95", "jnd_stimulus",
///  "jnd_stimulus_ci95"} and "weber_fraction" when the fit had a reference.
Json toJson(const PsychometricFit& fit);

/// {"procedure", "trials", ["reversals"], "threshold", ["log10_threshold_mean",
///  "log10_threshold_sd", "threshold_ci95"], "target_p", "finished"}: the fields a procedure has.
Json toJson(const ProcedureSummary& summary);

/// {"protocol", "file", "planned_trials" (null: adaptive), "resumed_trials", "new_trials",
///  "dropped_rows", "complete"} and "procedure" for an adaptive session.
Json toJson(const SimulationResult& result);

}  // namespace bioaware::psychophysics
