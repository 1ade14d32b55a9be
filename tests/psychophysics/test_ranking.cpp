// Ranking analysis, the reconstruction of trials from tables 4.2-4.4 and the recomputed
// accuracies (61%, 82%, 84% and the "Relative A." columns at the thesis's precision).
#include "bioaware/psychophysics/ranking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "bioaware/psychophysics/json.hpp"
#include "bioaware/psychophysics/thesis_tables.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::psychophysics;

TEST(Ranking, ConfusionOfHandMadeTrials) {
  std::vector<RankingTrial> trials(3);
  trials[0].ranked_as = {0, 1, 2, 3, 4};
  trials[1].ranked_as = {1, 0, 2, 3, 4};  // SS1 and SS2 swapped
  trials[2].ranked_as = {4, 3, 2, 1, 0};  // all reversed
  const auto r = analyzeRanking(trials);
  EXPECT_EQ(r.rankings, 3);
  EXPECT_EQ(r.confusion(0, 0), 1);
  EXPECT_EQ(r.confusion(0, 1), 1);
  EXPECT_EQ(r.confusion(0, 4), 1);
  EXPECT_EQ(r.confusion(2, 2), 3);
  EXPECT_EQ(r.confusion.trace(), 1 + 1 + 3 + 2 + 2);
  EXPECT_DOUBLE_EQ(r.total_accuracy, 9.0 / 15.0);
  EXPECT_DOUBLE_EQ(r.relative_accuracy[2], 1.0);
  EXPECT_DOUBLE_EQ(r.relative_accuracy[1], 1.0 / 3.0);
  for (int i = 0; i < kSpecimenCount; ++i) {
    EXPECT_EQ(r.confusion.row(i).sum(), 3);
    EXPECT_EQ(r.confusion.col(i).sum(), 3);
  }
  // The intervals of the same proportions: (4.7) at z = 1.96 and the chosen method.
  const auto& wald = r.relative_accuracy_wald_95[1];
  ASSERT_TRUE(wald.has_value());
  EXPECT_EQ(wald->lower, waldInterval(1, 3, 1.96).lower);
  EXPECT_EQ(r.total_accuracy_ci95->upper, binomialInterval(9, 15, 0.95, IntervalMethod::Wilson).upper);
  const auto j = analyzeRanking(trials, IntervalMethod::Jeffreys);
  EXPECT_EQ(j.relative_accuracy_ci95[4]->lower, binomialInterval(2, 3, 0.95, IntervalMethod::Jeffreys).lower);
  EXPECT_EQ(toJson(j)["ci_method"], "jeffreys");
  trials[0].ranked_as = {0, 0, 2, 3, 4};
  test::expectInputError([&] { analyzeRanking(trials); }, "ranked_as", "permutation");
}

TEST(Ranking, RowsWithoutAnswersHaveNoIntervalAndPrintNull) {
  ConfusionMatrix m = ConfusionMatrix::Zero();
  m(0, 0) = 2;
  m(1, 1) = 1;
  m(1, 0) = 1;
  const auto r = analyzeConfusion(m);
  EXPECT_TRUE(std::isnan(r.relative_accuracy[2]));
  EXPECT_FALSE(r.relative_accuracy_wald_95[2].has_value());
  EXPECT_FALSE(r.relative_accuracy_ci95[2].has_value());
  const auto j = toJson(r);
  EXPECT_TRUE(j["relative_accuracy"][2].is_null());
  EXPECT_TRUE(j["relative_accuracy_wald_95"][2].is_null());
  EXPECT_EQ(j["relative_accuracy_ci95"][1].size(), 2u);
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"confusion", "relative_accuracy", "total_accuracy", "rankings",
                                            "relative_accuracy_wald_95", "total_accuracy_wald_95",
                                            "relative_accuracy_ci95", "total_accuracy_ci95", "ci_method"}));
  // Counts that cannot be: negative, or summing beyond an int.
  m(3, 3) = -1;
  test::expectInputError([&] { analyzeConfusion(m); }, "confusion", "-1");
  m(3, 3) = 2000000000;
  m(4, 4) = 2000000000;
  test::expectInputError([&] { analyzeConfusion(m); }, "confusion", "4000000004");
}

TEST(Ranking, DecompositionRebuildsTheMatrix) {
  ConfusionMatrix m;
  m << 3, 1, 0, 0, 0,  //
      1, 2, 1, 0, 0,   //
      0, 1, 2, 1, 0,   //
      0, 0, 1, 2, 1,   //
      0, 0, 0, 1, 3;
  const auto rankings = rankingsFromConfusion(m);
  ASSERT_EQ(rankings.size(), 4u);
  ConfusionMatrix rebuilt = ConfusionMatrix::Zero();
  for (const auto& r : rankings) {
    EXPECT_TRUE(isPermutation(r));
    for (int i = 0; i < kSpecimenCount; ++i) ++rebuilt(i, r[i]);
  }
  EXPECT_EQ(rebuilt, m);
}

TEST(Ranking, DecompositionRejectsImpossibleMatrices) {
  ConfusionMatrix m = ConfusionMatrix::Identity() * 3;
  m(0, 1) = 1;  // row SS1 sums to 4
  try {
    rankingsFromConfusion(m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "confusion");
    EXPECT_NE(std::string(e.what()).find("row SS1"), std::string::npos) << e.what();
  }
  m = ConfusionMatrix::Identity() * 3;
  m(0, 0) = 2;
  m(0, 1) = 1;  // every row sums to 3, column SS1 to 2 and SS2 to 4
  try {
    rankingsFromConfusion(m);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("column SS1"), std::string::npos) << e.what();
  }
  m = ConfusionMatrix::Identity();
  m(2, 2) = -1;
  test::expectInputError([&] { rankingsFromConfusion(m); }, "confusion", "must be >= 0");
  // More rankings than a schedule holds are refused before any is built.
  m = ConfusionMatrix::Identity() * 10001;
  test::expectInputError([&] { rankingsFromConfusion(m); }, "confusion", "10001 rankings");
}

TEST(Ranking, ThesisTablesRecomputedFromTrials) {
  const auto tables = loadThesisRankingTables(defaultThesisRankingTablesPath());
  ASSERT_EQ(tables.size(), 3u);
  const double totals[] = {61, 82, 84};
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const auto& table = tables[k];
    const auto trials = reconstructRankingTrials(table);
    ASSERT_EQ(trials.size(), 30u) << table.id;
    EXPECT_EQ(trials.front().subject, "S01");
    EXPECT_EQ(trials.back().subject, "S10");
    EXPECT_EQ(trials.back().repetition, 3);
    const auto r = analyzeRanking(trials);
    EXPECT_EQ(r.confusion, table.confusion) << table.id;
    EXPECT_EQ(percentAsPrinted(r.total_accuracy), totals[k]) << table.id;
    EXPECT_EQ(percentAsPrinted(r.total_accuracy), table.stated_total_percent) << table.id;
    for (int i = 0; i < kSpecimenCount; ++i) {
      EXPECT_EQ(percentAsPrinted(r.relative_accuracy[i]), table.stated_relative_percent[i])
          << table.id << " " << specimenLabel(i);
    }
  }
  // Exact fractions: 92/150, 123/150, 126/150.
  EXPECT_DOUBLE_EQ(analyzeConfusion(tables[0].confusion).total_accuracy, 92.0 / 150.0);
  EXPECT_DOUBLE_EQ(analyzeConfusion(tables[1].confusion).total_accuracy, 123.0 / 150.0);
  EXPECT_DOUBLE_EQ(analyzeConfusion(tables[2].confusion).total_accuracy, 126.0 / 150.0);
}

TEST(Ranking, ThesisPrintsTruncatedPercentages) {
  EXPECT_EQ(percentAsPrinted(17.0 / 30), 56.0);  // table 4.2 SS4: 56.7% printed 56%
  EXPECT_EQ(percentAsPrinted(20.0 / 30), 66.0);  // table 4.2 SS5
  EXPECT_EQ(percentAsPrinted(0.82), 82.0);       // exact values stay exact
  EXPECT_EQ(percentAsPrinted(0.84), 84.0);
}

TEST(Ranking, BadTablesFileNamesTheField) {
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "/bad_tables.yaml";
  {
    std::ofstream f(path);
    f << "tables:\n  - id: t\n    condition: c\n    subjects: 10\n    repetitions: 3\n"
         "    confusion: [[30,0,0,0,0],[0,30,0,0,0],[0,0,30,0,0],[0,0,0,29.5,0],[0,0,0,0,30]]\n"
         "    stated_relative_accuracy_percent: [1,1,1,1,1]\n    stated_total_accuracy_percent: 1\n";
  }
  test::expectInputError([&] { loadThesisRankingTables(path); }, "confusion[3][3]", "29.5");
  {
    std::ofstream f(path);
    f << "tables:\n  - id: t\n    condition: c\n    subjects: 10\n    repetitions: 3\n"
         "    confusion: [[20,0,0,0,0],[0,20,0,0,0],[0,0,20,0,0],[0,0,0,20,0],[0,0,0,0,20]]\n"
         "    stated_relative_accuracy_percent: [1,1,1,1,1]\n    stated_total_accuracy_percent: 1\n";
  }
  test::expectInputError([&] { loadThesisRankingTables(path); }, "confusion", "20 rankings");
}
