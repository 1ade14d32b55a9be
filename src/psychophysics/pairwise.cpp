// Pairwise discrimination: schedule and analysis per comparison specimen.
#include "bioaware/psychophysics/pairwise.hpp"

#include <algorithm>
#include <array>
#include <random>
#include <stdexcept>

namespace bioaware::psychophysics {

std::vector<PairwiseTrial> pairwiseSchedule(const std::vector<std::string>& subjects,
                                            int repetitions, std::uint64_t seed, int standard) {
  if (repetitions < 1) throw std::invalid_argument("pairwiseSchedule: repetitions must be >= 1");
  if (standard < 0 || standard >= kSpecimenCount) throw std::invalid_argument("pairwiseSchedule: standard");
  std::mt19937_64 rng(seed);
  std::vector<int> comparisons;
  for (int i = 0; i < kSpecimenCount; ++i) if (i != standard) comparisons.push_back(i);
  std::vector<PairwiseTrial> out;
  for (const auto& subject : subjects) {
    for (int r = 1; r <= repetitions; ++r) {
      std::shuffle(comparisons.begin(), comparisons.end(), rng);
      for (int c : comparisons) {
        PairwiseTrial t;
        t.subject = subject;
        t.repetition = r;
        t.comparison = c;
        t.standard_first = std::bernoulli_distribution(0.5)(rng);
        out.push_back(t);
      }
    }
  }
  return out;
}

std::vector<ComparisonResult> analyzePairwise(const std::vector<PairwiseTrial>& trials, double z) {
  std::array<std::size_t, kSpecimenCount> n{}, correct{};
  for (const auto& t : trials) {
    if (t.comparison < 0 || t.comparison >= kSpecimenCount) {
      throw std::invalid_argument("analyzePairwise: comparison index out of range");
    }
    ++n[t.comparison];
    if (t.correct) ++correct[t.comparison];
  }
  std::vector<ComparisonResult> out;
  for (int i = 0; i < kSpecimenCount; ++i) {
    if (n[i] == 0) continue;
    out.push_back({i, estimateProportion(correct[i], n[i], z)});
  }
  return out;
}

Json pairwiseToJson(const std::vector<ComparisonResult>& results, IntervalMethod ci) {
  Json comparisons = Json::object();
  for (const auto& r : results) {
    const auto& e = r.estimate;
    comparisons[specimenLabel(r.comparison)] = {
        {"n", e.n},
        {"correct", e.successes},
        {"mean_correct", numberOrNull(e.mean)},
        {"wald_95", {numberOrNull(e.wald.lo), numberOrNull(e.wald.hi)}},
        {"wilson_95", {numberOrNull(e.wilson.lo), numberOrNull(e.wilson.hi)}}};
    const Interval i = binomialInterval(e.successes, e.n, 0.95, ci);
    comparisons[specimenLabel(r.comparison)]["ci95"] = {i.lo, i.hi};
  }
  return comparisons;
}

}  // namespace bioaware::psychophysics
