// Pairwise discrimination: schedule and analysis per comparison specimen.
#include "bioaware/psychophysics/pairwise.hpp"

#include <algorithm>
#include <array>
#include <random>

#include "bioaware/core/error.hpp"

namespace bioaware::psychophysics {

std::vector<PairwiseTrial> pairwiseSchedule(const std::vector<std::string>& subjects,
                                            int repetitions, std::uint64_t seed, int standard) {
  if (repetitions < 1) throw InputError("repetitions", "must be >= 1, got " + std::to_string(repetitions));
  if (subjects.size() * static_cast<std::size_t>(repetitions) > kMaxSessionsPerSchedule) {
    throw InputError("repetitions", "subjects x repetitions = " + std::to_string(subjects.size()) + " x " +
                                        std::to_string(repetitions) + " exceeds the limit " +
                                        std::to_string(kMaxSessionsPerSchedule));
  }
  if (standard < 0 || standard >= kSpecimenCount) {
    throw InputError("standard", "must be a specimen index 0..4, got " + std::to_string(standard));
  }
  std::mt19937_64 rng(seed);
  std::vector<int> comparisons;
  for (int i = 0; i < kSpecimenCount; ++i) if (i != standard) comparisons.push_back(i);
  std::vector<PairwiseTrial> out;
  out.reserve(subjects.size() * static_cast<std::size_t>(repetitions) * comparisons.size());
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

PairwiseAnalysis analyzePairwise(const std::vector<PairwiseTrial>& trials, IntervalMethod ci) {
  std::array<std::size_t, kSpecimenCount> n{}, correct{};
  for (const auto& t : trials) {
    if (t.comparison < 0 || t.comparison >= kSpecimenCount) {
      throw InputError("comparison", "must be a specimen index 0..4, got " + std::to_string(t.comparison));
    }
    ++n[t.comparison];
    if (t.correct) ++correct[t.comparison];
  }
  PairwiseAnalysis out;
  out.ci_method = ci;
  for (int i = 0; i < kSpecimenCount; ++i) {
    if (n[i] == 0) continue;
    ComparisonResult r;
    static_cast<ProportionEstimate&>(r) = estimateProportion(correct[i], n[i]);
    r.comparison = i;
    r.ci95 = binomialInterval(correct[i], n[i], 0.95, ci);
    out.comparisons.push_back(r);
  }
  return out;
}

}  // namespace bioaware::psychophysics
