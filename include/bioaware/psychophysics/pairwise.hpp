// Pairwise discrimination against the standard SS3 (ch. 4.2.3.1, 4.3.1): the trial record,
// the randomized schedule (comparisons and presentation order), and the analysis per comparison.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bioaware/psychophysics/intervals.hpp"
#include "bioaware/psychophysics/specimens.hpp"

namespace bioaware::psychophysics {

/// One pairwise trial: the standard and `comparison` presented in random order; the subject
/// says which one is softer; X = 1 (`correct`) when that is the softer one (ch. 4.3.1).
struct PairwiseTrial {
  std::string subject;
  int repetition = 1;           ///< 1-based
  int comparison = 0;           ///< specimen index 0..4, never the standard
  bool standard_first = true;   ///< presentation order
  bool correct = false;
};

/// The schedule of a session: for each subject and repetition, every comparison specimen
/// (all but the standard) once, in a random order, each with a random presentation order.
/// Deterministic in `seed` so an interrupted session resumes with the same schedule.
/// InputError naming `repetitions` (< 1, or subjects x repetitions > kMaxSessionsPerSchedule)
/// or `standard` (not 0..4).
std::vector<PairwiseTrial> pairwiseSchedule(const std::vector<std::string>& subjects,
                                            int repetitions, std::uint64_t seed,
                                            int standard = kStandard);

/// One comparison specimen's answers: n, correct, mean_correct, wald_95, wilson_95 (the
/// estimate) and ci95, the 95 % interval by the analysis's method.
struct ComparisonResult : ProportionEstimate {
  int comparison = 0;  ///< specimen index (the JSON key: specimenLabel, "SS1")
  Interval ci95;       ///< by PairwiseAnalysis::ci_method at 95 %
};

/// `psychophysics pairwise`: the comparisons with answers, in specimen order.
struct PairwiseAnalysis {
  std::vector<ComparisonResult> comparisons;
  IntervalMethod ci_method = IntervalMethod::Wilson;
};

/// Mean correct and intervals (4.7) per comparison specimen, and each one's 95 % interval by
/// `ci`. InputError naming `comparison` when a trial's specimen index is not 0..4.
PairwiseAnalysis analyzePairwise(const std::vector<PairwiseTrial>& trials,
                                 IntervalMethod ci = IntervalMethod::Wilson);

}  // namespace bioaware::psychophysics
