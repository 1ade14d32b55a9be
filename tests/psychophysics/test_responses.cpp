// Response files: good files read, bad cells named with file, line and column.
#include "bioaware/psychophysics/responses.hpp"

#include <gtest/gtest.h>

#include "bioaware/core/csv.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::psychophysics;

namespace {
std::vector<PairwiseTrial> pairwise(const std::string& text) { return pairwiseResponses(CsvTable::parse(text, "p.csv")); }
std::vector<RankingTrial> ranking(const std::string& text) { return rankingResponses(CsvTable::parse(text, "r.csv")); }
const std::string kRankingHeader = "subject,repetition,specimen,ranked_as\n";
std::string ranking1(const std::string& subject, int rep) {
  std::string s;
  const char* ranks[] = {"SS2", "SS1", "SS3", "SS4", "SS5"};
  for (int i = 0; i < 5; ++i) s += subject + "," + std::to_string(rep) + ",SS" + std::to_string(i + 1) + "," + ranks[i] + "\n";
  return s;
}
}  // namespace

TEST(Responses, PairwiseGoodFile) {
  const auto t = pairwise("correct,comparison,repetition,subject,extra\n1,SS1,1,A,x\n0,4,2,B,y\n");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].comparison, 0);
  EXPECT_TRUE(t[0].correct);
  EXPECT_EQ(t[1].comparison, 3);
  EXPECT_EQ(t[1].repetition, 2);
  EXPECT_EQ(t[1].subject, "B");
}

TEST(Responses, PairwiseBadCells) {
  const std::string h = "subject,repetition,comparison,correct\n";
  test::expectInputError([&] { pairwise(h + "A,1,SS1,2\n"); }, "p.csv:2", "column 'correct': expected 0 or 1, got '2'");
  test::expectInputError([&] { pairwise(h + "A,1,SS1,1\nA,1,SS9,1\n"); }, "p.csv:3", "column 'comparison'");
  test::expectInputError([&] { pairwise(h + "A,0,SS1,1\n"); }, "p.csv:2", "column 'repetition'");
  test::expectInputError([&] { pairwise(h + "A,1.5,SS1,1\n"); }, "p.csv:2", "'1.5'");
  test::expectInputError([&] { pairwise(h + ",1,SS1,1\n"); }, "p.csv:2", "column 'subject'");
  test::expectInputError([&] { pairwise("subject,repetition,correct\nA,1,1\n"); }, "p.csv", "missing column 'comparison'");
  test::expectInputError([&] { pairwise(h); }, "p.csv", "no responses");
}

TEST(Responses, RankingGroupsBySubjectAndRepetition) {
  const auto t = ranking(kRankingHeader + ranking1("A", 1) + ranking1("A", 2) + ranking1("B", 1));
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[1].repetition, 2);
  EXPECT_EQ(t[2].subject, "B");
  EXPECT_EQ(t[0].ranked_as, (Ranking{1, 0, 2, 3, 4}));
}

TEST(Responses, RankingBadRankings) {
  std::string dup = kRankingHeader + ranking1("A", 1);
  dup.replace(dup.find("A,1,SS5,SS5"), 11, "A,1,SS4,SS5");
  test::expectInputError([&] { ranking(dup); }, "r.csv:6", "SS4 appears twice in ranking subject 'A' repetition 1 (first on line 5)");
  std::string dup_rank = kRankingHeader + ranking1("A", 1);
  dup_rank.replace(dup_rank.find("A,1,SS5,SS5"), 11, "A,1,SS5,SS4");
  test::expectInputError([&] { ranking(dup_rank); }, "r.csv:6", "column 'ranked_as': SS4 given twice");
  std::string missing = kRankingHeader + ranking1("A", 1);
  missing.erase(missing.find("A,1,SS3"), std::string("A,1,SS3,SS3\n").size());
  test::expectInputError([&] { ranking(missing); }, "r.csv:2", "has no row for SS3");
  test::expectInputError([&] { ranking(kRankingHeader + "A,1,SS1,SS0\n"); }, "r.csv:2", "column 'ranked_as': expected SS1..SS5");
}
