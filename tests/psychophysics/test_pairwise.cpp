// Pairwise schedule (balanced, random, reproducible) and its analysis per comparison.
#include "bioaware/psychophysics/pairwise.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "bioaware/psychophysics/json.hpp"
#include "test_util.hpp"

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
  using bioaware::test::expectInputError;
  expectInputError([&] { pairwiseSchedule(subjects, 0, 1); }, "repetitions", "0");
  expectInputError([&] { pairwiseSchedule(subjects, 5000, 1); }, "repetitions", "10000");  // 3 x 5000 > 10000
  expectInputError([&] { pairwiseSchedule(subjects, 1, 1, 5); }, "standard", "5");
}

TEST(Pairwise, AnalysisGroupsByComparison) {
  std::vector<PairwiseTrial> trials;
  for (int k = 0; k < 30; ++k) trials.push_back({"S", 1, 0, true, k < 27});
  for (int k = 0; k < 30; ++k) trials.push_back({"S", 1, 3, false, k < 18});
  const auto a = analyzePairwise(trials, IntervalMethod::ClopperPearson);
  const auto& r = a.comparisons;
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].comparison, 0);
  EXPECT_EQ(r[0].n, 30u);
  EXPECT_EQ(r[0].correct, 27u);
  EXPECT_DOUBLE_EQ(r[0].mean_correct, 0.9);
  EXPECT_EQ(r[1].comparison, 3);
  EXPECT_DOUBLE_EQ(r[1].mean_correct, 0.6);
  EXPECT_DOUBLE_EQ(r[1].wald_95.lower, waldInterval(18, 30).lower);
  EXPECT_EQ(r[1].ci95.lower, binomialInterval(18, 30, 0.95, IntervalMethod::ClopperPearson).lower);
  EXPECT_EQ(a.ci_method, IntervalMethod::ClopperPearson);
  // The JSON of `psychophysics pairwise`: the comparisons by label, each with its fields as keys.
  const auto top = toJson(a);
  EXPECT_EQ(top["ci_method"], "clopper-pearson");
  const auto& j = top["comparisons"];
  EXPECT_EQ(j["SS4"]["n"], 30);
  EXPECT_EQ(j["SS1"]["correct"], 27);
  EXPECT_DOUBLE_EQ(j["SS1"]["mean_correct"].get<double>(), 0.9);
  EXPECT_EQ(j["SS1"]["wilson_95"].size(), 2u);
  EXPECT_EQ(j["SS4"]["ci95"][1].get<double>(), r[1].ci95.upper);
  EXPECT_FALSE(j.contains("SS2"));
  std::vector<std::string> keys;
  for (auto it = j["SS4"].begin(); it != j["SS4"].end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"n", "correct", "mean_correct", "wald_95", "wilson_95", "ci95"}));
  // A trial naming no specimen is bad input.
  trials.push_back({"S", 1, 7, true, true});
  bioaware::test::expectInputError([&] { analyzePairwise(trials); }, "comparison", "7");
}
