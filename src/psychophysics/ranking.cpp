// Ranking: confusion matrix, accuracies, and rankings reconstructed from a confusion matrix.
#include "bioaware/psychophysics/ranking.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "bioaware/core/error.hpp"

namespace bioaware::psychophysics {
namespace {

constexpr int kRanks = kSpecimenCount;

/// Kuhn's augmenting path from row `r` over the positive entries of `m`.
bool augmentingPath(const ConfusionMatrix& m, int r, std::array<bool, kRanks>& seen, std::array<int, kRanks>& row_of_col) {
  for (int c = 0; c < kRanks; ++c) {
    if (m(r, c) <= 0 || seen[c]) continue;
    seen[c] = true;
    if (row_of_col[c] < 0 || augmentingPath(m, row_of_col[c], seen, row_of_col)) {
      row_of_col[c] = r;
      return true;
    }
  }
  return false;
}

/// Every count >= 0, and their sum an int (the accuracies divide by it).
void checkConfusionCounts(const ConfusionMatrix& confusion) {
  long long total = 0;
  for (int i = 0; i < kRanks; ++i) {
    for (int j = 0; j < kRanks; ++j) {
      if (confusion(i, j) < 0) {
        throw InputError("confusion", "the count of " + specimenLabel(i) + " ranked as " + specimenLabel(j) +
                                          " must be >= 0, got " + std::to_string(confusion(i, j)));
      }
      total += confusion(i, j);
    }
  }
  if (total > std::numeric_limits<int>::max()) {
    throw InputError("confusion", "the counts sum to " + std::to_string(total) + ", more than " +
                                      std::to_string(std::numeric_limits<int>::max()));
  }
}

}  // namespace

bool isPermutation(const Ranking& r) {
  std::array<bool, kRanks> used{};
  for (int v : r) {
    if (v < 0 || v >= kRanks || used[v]) return false;
    used[v] = true;
  }
  return true;
}

std::vector<RankingTrial> rankingSchedule(const std::vector<std::string>& subjects, int repetitions,
                                          std::uint64_t seed) {
  if (repetitions < 1) throw InputError("repetitions", "must be >= 1, got " + std::to_string(repetitions));
  if (subjects.size() * static_cast<std::size_t>(repetitions) > kMaxSessionsPerSchedule) {
    throw InputError("repetitions", "subjects x repetitions = " + std::to_string(subjects.size()) + " x " +
                                        std::to_string(repetitions) + " exceeds the limit " +
                                        std::to_string(kMaxSessionsPerSchedule));
  }
  std::mt19937_64 rng(seed);
  std::vector<RankingTrial> out;
  out.reserve(subjects.size() * static_cast<std::size_t>(repetitions));
  for (const auto& subject : subjects) {
    for (int r = 1; r <= repetitions; ++r) {
      RankingTrial t;
      t.subject = subject;
      t.repetition = r;
      std::iota(t.presentation.begin(), t.presentation.end(), 0);
      std::shuffle(t.presentation.begin(), t.presentation.end(), rng);
      out.push_back(t);
    }
  }
  return out;
}

RankingResult analyzeConfusion(const ConfusionMatrix& confusion, IntervalMethod ci) {
  checkConfusionCounts(confusion);
  RankingResult res;
  res.confusion = confusion;
  res.ci_method = ci;
  // The intervals of k of n answers, none when no answer was given.
  auto wald = [](int k, int n) -> std::optional<Interval> {
    if (n <= 0) return std::nullopt;
    return waldInterval(static_cast<std::size_t>(k), static_cast<std::size_t>(n), kThesisZ95);
  };
  auto other = [ci](int k, int n) -> std::optional<Interval> {
    if (n <= 0) return std::nullopt;
    return binomialInterval(static_cast<std::size_t>(k), static_cast<std::size_t>(n), 0.95, ci);
  };
  for (int i = 0; i < kRanks; ++i) {
    const int row = confusion.row(i).sum();
    res.relative_accuracy[i] = row > 0 ? static_cast<double>(confusion(i, i)) / row
                                       : std::numeric_limits<double>::quiet_NaN();
    res.relative_accuracy_wald_95[i] = wald(confusion(i, i), row);
    res.relative_accuracy_ci95[i] = other(confusion(i, i), row);
  }
  const int total = confusion.sum();
  res.rankings = total / kRanks;
  res.total_accuracy = total > 0 ? static_cast<double>(confusion.trace()) / total
                                 : std::numeric_limits<double>::quiet_NaN();
  res.total_accuracy_wald_95 = wald(confusion.trace(), total);
  res.total_accuracy_ci95 = other(confusion.trace(), total);
  return res;
}

RankingResult analyzeRanking(const std::vector<RankingTrial>& trials, IntervalMethod ci) {
  ConfusionMatrix c = ConfusionMatrix::Zero();
  for (const auto& t : trials) {
    if (!isPermutation(t.ranked_as)) throw InputError("ranked_as", "is not a permutation of the ranks 0..4");
    for (int i = 0; i < kRanks; ++i) ++c(i, t.ranked_as[i]);
  }
  RankingResult res = analyzeConfusion(c, ci);
  res.rankings = static_cast<int>(trials.size());
  return res;
}

std::vector<Ranking> rankingsFromConfusion(const ConfusionMatrix& confusion) {
  checkConfusionCounts(confusion);
  const int R = confusion.row(0).sum();
  for (int i = 0; i < kRanks; ++i) {
    if (confusion.row(i).sum() != R) {
      throw InputError("confusion", "row " + specimenLabel(i) + " sums to " + std::to_string(confusion.row(i).sum()) +
                                        ", row SS1 to " + std::to_string(R));
    }
  }
  for (int i = 0; i < kRanks; ++i) {
    if (confusion.col(i).sum() != R) {
      throw InputError("confusion", "column " + specimenLabel(i) + " sums to " + std::to_string(confusion.col(i).sum()) +
                                        ", rows to " + std::to_string(R) + " (every ranking uses every rank once)");
    }
  }
  if (static_cast<std::size_t>(R) > kMaxSessionsPerSchedule) {
    throw InputError("confusion", "holds " + std::to_string(R) + " rankings, more than the " +
                                      std::to_string(kMaxSessionsPerSchedule) + " rebuilt at most");
  }
  // Birkhoff-von Neumann: a matrix with equal row and column sums always has a perfect
  // matching on its positive entries (Hall); remove it and repeat.
  ConfusionMatrix rest = confusion;
  std::vector<Ranking> out;
  while (rest.sum() > 0) {
    std::array<int, kRanks> row_of_col;
    row_of_col.fill(-1);
    for (int r = 0; r < kRanks; ++r) {
      std::array<bool, kRanks> seen{};
      if (!augmentingPath(rest, r, seen, row_of_col)) {
        throw std::logic_error("rankingsFromConfusion: no perfect matching (cannot happen)");
      }
    }
    Ranking ranking{};
    int multiplicity = std::numeric_limits<int>::max();
    for (int c = 0; c < kRanks; ++c) {
      ranking[row_of_col[c]] = c;
      multiplicity = std::min(multiplicity, rest(row_of_col[c], c));
    }
    for (int i = 0; i < kRanks; ++i) rest(i, ranking[i]) -= multiplicity;
    for (int k = 0; k < multiplicity; ++k) out.push_back(ranking);
  }
  return out;
}

}  // namespace bioaware::psychophysics
