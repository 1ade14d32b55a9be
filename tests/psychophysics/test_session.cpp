// The session runner: an interrupted and resumed session (also after a torn write) leaves
// exactly the file an uninterrupted one does; a file from another session is refused.
#include "bioaware/psychophysics/session.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bioaware/psychophysics/responses.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::psychophysics;
namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tempPath(const std::string& name) {
  const std::string p = ::testing::TempDir() + "/bioaware_session_" + name;
  fs::remove(p);
  return p;
}

/// Answers like `inner` but interrupts at trial `stop_at` (once).
TrialResponder interruptAt(TrialResponder inner, std::size_t stop_at, int* calls) {
  return [inner, stop_at, calls](std::size_t i) -> std::optional<std::vector<std::vector<std::string>>> {
    ++*calls;
    if (i == stop_at) return std::nullopt;
    return inner(i);
  };
}

const std::vector<std::string> kSubjects = {"S01", "S02", "S03", "S04"};

}  // namespace

TEST(Session, PairwiseInterruptedAndResumedEqualsUninterrupted) {
  const auto schedule = pairwiseSchedule(kSubjects, 3, 5);
  const auto plan = pairwisePlan(schedule);
  WeberObserver observer;
  observer.weber_fraction = 0.15;
  const auto responder = pairwiseObserverResponder(schedule, observer, 99);

  const std::string whole = tempPath("pairwise_whole.csv");
  const auto s0 = runSession(plan, whole, responder);
  EXPECT_TRUE(s0.complete);
  EXPECT_EQ(s0.new_trials, schedule.size());

  const std::string parts = tempPath("pairwise_parts.csv");
  int calls = 0;
  auto s1 = runSession(plan, parts, interruptAt(responder, 17, &calls));
  EXPECT_FALSE(s1.complete);
  EXPECT_EQ(s1.new_trials, 17u);
  // Trials 1..17 are on disk already, before any resume.
  EXPECT_EQ(readPairwiseResponses(parts).size(), 17u);
  // A crash in the middle of the next write: a torn line.
  { std::ofstream(parts, std::ios::app) << "18,S02,2,SS"; }
  calls = 0;
  auto s2 = runSession(plan, parts, interruptAt(responder, 30, &calls));
  EXPECT_EQ(s2.resumed_trials, 17u);
  EXPECT_EQ(s2.dropped_rows, 1u);
  EXPECT_EQ(s2.new_trials, 13u);
  EXPECT_EQ(calls, 14);  // trials 17..30: no trial answered twice
  auto s3 = runSession(plan, parts, responder);
  EXPECT_EQ(s3.resumed_trials, 30u);
  EXPECT_TRUE(s3.complete);
  EXPECT_EQ(slurp(parts), slurp(whole));
  // Running a complete session again changes nothing.
  calls = 0;
  auto s4 = runSession(plan, parts, interruptAt(responder, 0, &calls));
  EXPECT_TRUE(s4.complete);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(slurp(parts), slurp(whole));
  // And the file is a valid response file for the analysis.
  const auto trials = readPairwiseResponses(whole);
  EXPECT_EQ(trials.size(), schedule.size());
  for (std::size_t i = 0; i < trials.size(); ++i) EXPECT_EQ(trials[i].comparison, schedule[i].comparison);
}

TEST(Session, RankingIncompleteTrialIsAskedAgain) {
  const auto schedule = rankingSchedule(kSubjects, 3, 8);
  const auto plan = rankingPlan(schedule);
  WeberObserver observer;
  observer.weber_fraction = 0.2;
  const auto responder = rankingObserverResponder(schedule, observer, 3);
  const std::string whole = tempPath("ranking_whole.csv");
  ASSERT_TRUE(runSession(plan, whole, responder).complete);
  const std::string parts = tempPath("ranking_parts.csv");
  int calls = 0;
  EXPECT_EQ(runSession(plan, parts, interruptAt(responder, 5, &calls)).new_trials, 5u);
  // Two complete rows of trial 6 and a torn third (as if the process died mid-write).
  {
    const std::string w = slurp(whole);
    std::size_t pos = 0;
    for (int line = 0; line < 1 + 5 * 5 + 2; ++line) pos = w.find('\n', pos) + 1;
    std::ofstream(parts, std::ios::app) << w.substr(slurp(parts).size(), pos - slurp(parts).size()) << "6,S02,3,SS1-";
  }
  const auto s = runSession(plan, parts, responder);
  EXPECT_EQ(s.resumed_trials, 5u);
  EXPECT_EQ(s.dropped_rows, 3u);
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(slurp(parts), slurp(whole));
  const auto trials = readRankingResponses(whole);
  ASSERT_EQ(trials.size(), schedule.size());
  for (const auto& t : trials) EXPECT_TRUE(isPermutation(t.ranked_as));
}

TEST(Session, RefusesAnotherSessionsFile) {
  const auto plan = pairwisePlan(pairwiseSchedule(kSubjects, 3, 5));
  const auto other = pairwisePlan(pairwiseSchedule(kSubjects, 3, 6));
  WeberObserver observer;
  const std::string path = tempPath("other.csv");
  int calls = 0;
  runSession(other, path, interruptAt(pairwiseObserverResponder(pairwiseSchedule(kSubjects, 3, 6), observer, 1), 4, &calls));
  const std::string before = slurp(path);
  // Seeds 5 and 6 differ in their first trials' comparison or order: the resume is refused.
  test::expectInputError([&] { runSession(plan, path, [](std::size_t) { return std::nullopt; }); }, path + ":", "another session");
  EXPECT_EQ(slurp(path), before);  // and nothing was touched
  const std::string bad_header = tempPath("bad_header.csv");
  { std::ofstream(bad_header) << "a,b,c\n"; }
  test::expectInputError([&] { runSession(plan, bad_header, [](std::size_t) { return std::nullopt; }); },
                         bad_header + ":1", "header 'a,b,c'");
}
