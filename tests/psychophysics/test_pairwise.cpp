// Pairwise schedule (balanced, random, reproducible) and its analysis per comparison.
#include "bioaware/psychophysics/pairwise.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace bioaware::psychophysics;

TEST(Pairwise, ScheduleIsBalancedAndReproducible) {
  const std::vector<std::string> subjects = {"A", "B", "C"};
  const auto s = pairwiseSchedule(subjects, 3, 42);
  ASSERT_EQ(s.size(), 3u * 3u * 4u);
  std::map<std::pair<std::string, int>, std::multiset<int>> seen;
  int standard_first = 0;
  for (const auto& t : s) {
    EXPECT_NE(t.comparison, kStandard);
    seen[{t.subject, t.repetition}].insert(t.comparison);
    standard_first += t.standard_first;
  }
  for (const auto& [key, comparisons] : seen) EXPECT_EQ(comparisons, (std::multiset<int>{0, 1, 3, 4}));
  EXPECT_GT(standard_first, 4);   // both presentation orders occur (P(fail) ~ 1e-6)
  EXPECT_LT(standard_first, 32);
  const auto again = pairwiseSchedule(subjects, 3, 42);
  const auto other = pairwiseSchedule(subjects, 3, 43);
  bool same = true, differs = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    same = same && again[i].comparison == s[i].comparison && again[i].standard_first == s[i].standard_first;
    differs = differs || other[i].comparison != s[i].comparison || other[i].standard_first != s[i].standard_first;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
  EXPECT_THROW(pairwiseSchedule(subjects, 0, 1), std::invalid_argument);
}

TEST(Pairwise, AnalysisGroupsByComparison) {
  std::vector<PairwiseTrial> trials;
  for (int k = 0; k < 30; ++k) trials.push_back({"S", 1, 0, true, k < 27});
  for (int k = 0; k < 30; ++k) trials.push_back({"S", 1, 3, false, k < 18});
  const auto r = analyzePairwise(trials);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].comparison, 0);
  EXPECT_EQ(r[0].estimate.n, 30u);
  EXPECT_DOUBLE_EQ(r[0].estimate.mean, 0.9);
  EXPECT_EQ(r[1].comparison, 3);
  EXPECT_DOUBLE_EQ(r[1].estimate.mean, 0.6);
  EXPECT_DOUBLE_EQ(r[1].estimate.wald.lo, waldInterval(18, 30).lo);
  const auto j = pairwiseToJson(r);
  EXPECT_EQ(j["SS4"]["n"], 30);
  EXPECT_DOUBLE_EQ(j["SS1"]["mean_correct"].get<double>(), 0.9);
  EXPECT_EQ(j["SS1"]["wilson_95"].size(), 2u);
  EXPECT_FALSE(j.contains("SS2"));
}
