// Ranking: confusion matrix, accuracies, and rankings reconstructed from a confusion matrix.
#include "bioaware/psychophysics/ranking.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace bioaware::psychophysics {
namespace {

constexpr int K = kSpecimenCount;

/// Kuhn's augmenting path from row `r` over the positive entries of `m`.
bool augment(const ConfusionMatrix& m, int r, std::array<bool, K>& seen, std::array<int, K>& row_of_col) {
  for (int c = 0; c < K; ++c) {
    if (m(r, c) <= 0 || seen[c]) continue;
    seen[c] = true;
    if (row_of_col[c] < 0 || augment(m, row_of_col[c], seen, row_of_col)) {
      row_of_col[c] = r;
      return true;
    }
  }
  return false;
}

}  // namespace

bool isPermutation(const Ranking& r) {
  std::array<bool, K> used{};
  for (int v : r) {
    if (v < 0 || v >= K || used[v]) return false;
    used[v] = true;
  }
  return true;
}

std::vector<RankingTrial> rankingSchedule(const std::vector<std::string>& subjects, int repetitions,
                                          std::uint64_t seed) {
  if (repetitions < 1) throw std::invalid_argument("rankingSchedule: repetitions must be >= 1");
  std::mt19937_64 rng(seed);
  std::vector<RankingTrial> out;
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

RankingResult analyzeConfusion(const ConfusionMatrix& confusion) {
  RankingResult res;
  res.confusion = confusion;
  for (int i = 0; i < K; ++i) {
    const int row = confusion.row(i).sum();
    res.relative_accuracy[i] = row > 0 ? static_cast<double>(confusion(i, i)) / row
                                       : std::numeric_limits<double>::quiet_NaN();
  }
  const int total = confusion.sum();
  res.rankings = total / K;
  res.total_accuracy = total > 0 ? static_cast<double>(confusion.trace()) / total
                                 : std::numeric_limits<double>::quiet_NaN();
  return res;
}

RankingResult analyzeRanking(const std::vector<RankingTrial>& trials) {
  ConfusionMatrix c = ConfusionMatrix::Zero();
  for (const auto& t : trials) {
    if (!isPermutation(t.ranked_as)) throw std::invalid_argument("analyzeRanking: ranked_as is not a permutation");
    for (int i = 0; i < K; ++i) ++c(i, t.ranked_as[i]);
  }
  RankingResult res = analyzeConfusion(c);
  res.rankings = static_cast<int>(trials.size());
  return res;
}

std::vector<Ranking> rankingsFromConfusion(const ConfusionMatrix& confusion) {
  if ((confusion.array() < 0).any()) throw std::invalid_argument("rankingsFromConfusion: negative count");
  const int R = confusion.row(0).sum();
  for (int i = 0; i < K; ++i) {
    if (confusion.row(i).sum() != R) {
      throw std::invalid_argument("rankingsFromConfusion: row " + specimenLabel(i) + " sums to " +
                                  std::to_string(confusion.row(i).sum()) + ", row SS1 to " + std::to_string(R));
    }
  }
  for (int i = 0; i < K; ++i) {
    if (confusion.col(i).sum() != R) {
      throw std::invalid_argument("rankingsFromConfusion: column " + specimenLabel(i) + " sums to " +
                                  std::to_string(confusion.col(i).sum()) + ", rows to " + std::to_string(R) +
                                  " (every ranking uses every rank once)");
    }
  }
  // Birkhoff-von Neumann: a matrix with equal row and column sums always has a perfect
  // matching on its positive entries (Hall); remove it and repeat.
  ConfusionMatrix rest = confusion;
  std::vector<Ranking> out;
  while (rest.sum() > 0) {
    std::array<int, K> row_of_col;
    row_of_col.fill(-1);
    for (int r = 0; r < K; ++r) {
      std::array<bool, K> seen{};
      if (!augment(rest, r, seen, row_of_col)) {
        throw std::logic_error("rankingsFromConfusion: no perfect matching (cannot happen)");
      }
    }
    Ranking ranking{};
    int multiplicity = std::numeric_limits<int>::max();
    for (int c = 0; c < K; ++c) {
      ranking[row_of_col[c]] = c;
      multiplicity = std::min(multiplicity, rest(row_of_col[c], c));
    }
    for (int i = 0; i < K; ++i) rest(i, ranking[i]) -= multiplicity;
    for (int k = 0; k < multiplicity; ++k) out.push_back(ranking);
  }
  return out;
}

Json rankingToJson(const RankingResult& result, IntervalMethod ci) {
  Json confusion = Json::array();
  for (int i = 0; i < K; ++i) {
    Json row = Json::array();
    for (int j = 0; j < K; ++j) row.push_back(result.confusion(i, j));
    confusion.push_back(row);
  }
  Json relative = Json::array(), relative_wald = Json::array(), relative_ci = Json::array();
  auto wald = [](int k, int n) -> Json {
    if (n <= 0) return nullptr;
    const Interval i = waldInterval(static_cast<std::size_t>(k), static_cast<std::size_t>(n));
    return Json::array({i.lo, i.hi});
  };
  auto other = [ci](int k, int n) -> Json {
    if (n <= 0) return nullptr;
    const Interval i = binomialInterval(static_cast<std::size_t>(k), static_cast<std::size_t>(n), 0.95, ci);
    return Json::array({i.lo, i.hi});
  };
  for (int i = 0; i < K; ++i) {
    relative.push_back(numberOrNull(result.relative_accuracy[i]));
    relative_wald.push_back(wald(result.confusion(i, i), result.confusion.row(i).sum()));
    relative_ci.push_back(other(result.confusion(i, i), result.confusion.row(i).sum()));
  }
  return Json{{"confusion", confusion},
              {"relative_accuracy", relative},
              {"total_accuracy", numberOrNull(result.total_accuracy)},
              {"rankings", result.rankings},
              {"relative_accuracy_wald_95", relative_wald},
              {"total_accuracy_wald_95", wald(result.confusion.trace(), result.confusion.sum())},
              {"relative_accuracy_ci95", relative_ci},
              {"total_accuracy_ci95", other(result.confusion.trace(), result.confusion.sum())}};
}

}  // namespace bioaware::psychophysics
