// Pairwise discrimination against the standard SS3 (ch. 4.2.3.1, 4.3.1): the trial record,
// the randomized schedule (comparisons and presentation order), and the analysis per comparison.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bioaware/core/json.hpp"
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
std::vector<PairwiseTrial> pairwiseSchedule(const std::vector<std::string>& subjects,
                                            int repetitions, std::uint64_t seed,
                                            int standard = kStandard);

struct ComparisonResult {
  int comparison = 0;  ///< specimen index
  ProportionEstimate estimate;
};

/// Mean correct and intervals (4.7) per comparison specimen, in specimen order.
std::vector<ComparisonResult> analyzePairwise(const std::vector<PairwiseTrial>& trials,
                                              double z = kThesisZ95);

/// {"SS1":{"n":..,"mean_correct":..,"wald_95":[lo,hi],"wilson_95":[lo,hi],"ci95":[lo,hi]},...}:
/// wald_95 is (4.7) as the thesis (z = 1.96), ci95 the 95 % interval by `ci`.
Json pairwiseToJson(const std::vector<ComparisonResult>& results, IntervalMethod ci = IntervalMethod::wilson);

}  // namespace bioaware::psychophysics
