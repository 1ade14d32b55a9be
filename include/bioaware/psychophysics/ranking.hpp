// Ranking of SS1-SS5 (ch. 4.2.3.2, 4.3.2): the trial record, the confusion matrix (rows: true
// specimen, columns: ranked as), relative and total accuracy, and the reconstruction of
// per-trial rankings from a confusion matrix (tables 4.2-4.4 give only the matrices).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bioaware/psychophysics/intervals.hpp"
#include "bioaware/psychophysics/specimens.hpp"

namespace bioaware::psychophysics {

using Ranking = std::array<int, kSpecimenCount>;  ///< ranked_as[specimen], a permutation of 0..4
using ConfusionMatrix = Eigen::Matrix<int, kSpecimenCount, kSpecimenCount>;

/// One ranking trial: the five specimens presented in `presentation` order and sorted by the
/// subject from softest to stiffest; `ranked_as[i] = j` means specimen i was put j-th softest.
struct RankingTrial {
  std::string subject;
  int repetition = 1;  ///< 1-based
  Ranking presentation{0, 1, 2, 3, 4};
  Ranking ranked_as{0, 1, 2, 3, 4};
};

/// True when `r` is a permutation of 0..4.
bool isPermutation(const Ranking& r);

/// Random presentation orders for each subject and repetition (deterministic in `seed`).
/// InputError naming `repetitions` (< 1, or subjects x repetitions > kMaxSessionsPerSchedule).
std::vector<RankingTrial> rankingSchedule(const std::vector<std::string>& subjects, int repetitions,
                                          std::uint64_t seed);

/// `psychophysics ranking`: the confusion matrix and the accuracies with their intervals. A row
/// with no answer has a NaN accuracy and no interval (null in JSON).
struct RankingResult {
  ConfusionMatrix confusion = ConfusionMatrix::Zero();  ///< rows true specimen, cols ranked as
  std::array<double, kSpecimenCount> relative_accuracy{};  ///< diagonal / row sum ("Relative A.")
  double total_accuracy = 0.0;  ///< trace / sum ("Total A.", "the sum of all correct answers")
  int rankings = 0;
  /// (4.7) as the thesis (z = 1.96) on each row's diagonal, and on the trace.
  std::array<std::optional<Interval>, kSpecimenCount> relative_accuracy_wald_95{};
  std::optional<Interval> total_accuracy_wald_95;
  /// The 95 % interval by `ci_method`, for the same proportions.
  std::array<std::optional<Interval>, kSpecimenCount> relative_accuracy_ci95{};
  std::optional<Interval> total_accuracy_ci95;
  IntervalMethod ci_method = IntervalMethod::Wilson;
};

/// InputError naming `ranked_as` when a trial's ranking is not a permutation of 0..4.
RankingResult analyzeRanking(const std::vector<RankingTrial>& trials, IntervalMethod ci = IntervalMethod::Wilson);
/// The accuracies of a confusion matrix given directly. InputError naming `confusion` for a
/// negative count.
RankingResult analyzeConfusion(const ConfusionMatrix& confusion, IntervalMethod ci = IntervalMethod::Wilson);

/// Rankings whose confusion matrix is exactly `confusion`: a Birkhoff-von Neumann
/// decomposition (repeatedly a perfect matching on the positive entries, by augmenting paths).
/// Exists iff every row and column sums to the same number R; returns R rankings.
/// InputError naming `confusion` (and the row or column) otherwise.
std::vector<Ranking> rankingsFromConfusion(const ConfusionMatrix& confusion);

}  // namespace bioaware::psychophysics
