// The Psychophysics page's session: message validation, trials in the module's schedule,
// answers in a CSV the module's readers (and so `bioaware psychophysics`) re-analyse.
#include <gtest/gtest.h>

#include <filesystem>

#include "bioaware/core/error.hpp"
#include "bioaware/psychophysics/pairwise.hpp"
#include "bioaware/psychophysics/ranking.hpp"
#include "bioaware/psychophysics/responses.hpp"
#include "bioaware/server/protocol.hpp"
#include "bioaware/server/psychophysics_session.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::server;
namespace psy = bioaware::psychophysics;

namespace {
std::string tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("bioaware-psy-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d.string();
}
PsyRequest msg(const std::string& text, const std::string& token = "") {
  ProtocolContext ctx;
  ctx.token = token;
  Message m = parseMessage(text, ctx);
  EXPECT_EQ(m.kind, Message::Kind::psy);
  return m.psy;
}
}  // namespace

TEST(PsychophysicsSession, MalformedMessagesNameTheField) {
  ProtocolContext ctx;
  auto bad = [&](const std::string& text, const std::string& field, const std::string& detail) {
    test::expectInputError([&] { parseMessage(text, ctx); }, field, detail);
  };
  bad(R"({"type":"psy_start","mode":"triangle","subject":"s1"})", "mode", "pairwise, ranking, staircase-1u2d");
  bad(R"({"type":"psy_start","mode":"pairwise"})", "subject", "missing");
  bad(R"({"type":"psy_start","mode":"pairwise","subject":"a b"})", "subject", "A-Z");
  bad(R"({"type":"psy_start","mode":"pairwise","subject":"s","repetitions":0})", "repetitions", "1..10");
  bad(R"({"type":"psy_start","mode":"pairwise","subject":"s","repetitions":2.5})", "repetitions", "integer");
  bad(R"({"type":"psy_start","mode":"pairwise","subject":"s","extra":1})", "extra", "unknown field");
  bad(R"({"type":"psy_answer","softer_interval":1})", "trial", "missing");
  bad(R"({"type":"psy_answer","trial":1,"softer_interval":3})", "softer_interval", "1..2");
  bad(R"({"type":"psy_answer","trial":1,"softer_interval":0})", "softer_interval", "1..2");
  bad(R"({"type":"psy_answer","trial":1})", "psy_answer", "exactly one");
  bad(R"({"type":"psy_answer","trial":1,"ranking":["SS1","SS2","SS3","SS4"]})", "ranking", "5 specimens");
  bad(R"({"type":"psy_answer","trial":1,"ranking":["SS1","SS2","SS3","SS4","SS6"]})", "ranking", "SS1..SS5");
  bad(R"({"type":"psy_answer","trial":1,"ranking":["SS1","SS2","SS3","SS4","SS1"]})", "ranking", "twice");
  ctx.token = "secret-token";
  bad(R"({"type":"psy_answer","trial":1,"softer_interval":1})", "token", "required");
}

TEST(PsychophysicsSession, AnswersWithoutSessionOrForAnotherTrialAreRefused) {
  const std::string dir = tempDir("refuse");
  PsychophysicsSession s(dir);
  test::expectInputError([&] { s.answer(msg(R"({"type":"psy_answer","trial":1,"softer_interval":1})")); }, "trial",
                         "no psychophysics session");
  s.start(msg(R"({"type":"psy_start","mode":"pairwise","subject":"s1","seed":3})"), "t");
  test::expectInputError([&] { s.answer(msg(R"({"type":"psy_answer","trial":2,"softer_interval":1})")); }, "trial",
                         "current trial is 1");
  test::expectInputError(
      [&] { s.answer(msg(R"({"type":"psy_answer","trial":1,"ranking":["SS1","SS2","SS3","SS4","SS5"]})")); },
      "ranking", "pairwise session");
  EXPECT_EQ(s.json()["answered"], 0);
  std::filesystem::remove_all(dir);
}

TEST(PsychophysicsSession, PairwiseAnswersFollowTheScheduleAndReadBack) {
  const std::string dir = tempDir("pairwise");
  PsychophysicsSession s(dir);
  Json j = s.start(msg(R"({"type":"psy_start","mode":"pairwise","subject":"s1","repetitions":2,"seed":11})"), "t");
  const auto schedule = psy::pairwiseSchedule({"s1"}, 2, 11);
  ASSERT_EQ(j["trials"], schedule.size());
  // Always name the first interval: correct exactly when the first is the softer specimen.
  std::vector<bool> expected;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const Json& t = j["trial"];
    ASSERT_EQ(t["trial"], i + 1);
    const std::string first = t["intervals"][0], second = t["intervals"][1];
    const std::string comp = psy::specimenLabel(schedule[i].comparison);
    EXPECT_EQ(schedule[i].standard_first ? second : first, comp);
    const int f = *psy::parseSpecimen(first), g = *psy::parseSpecimen(second);
    expected.push_back(psy::kTable41Stiffness_N_per_m[f] < psy::kTable41Stiffness_N_per_m[g]);
    j = s.answer(msg(R"({"type":"psy_answer","trial":)" + std::to_string(i + 1) + R"(,"softer_interval":1})"));
  }
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_TRUE(j["trial"].is_null());
  const auto trials = psy::readPairwiseResponses(j["csv"].get<std::string>());
  ASSERT_EQ(trials.size(), schedule.size());
  int correct = 0;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    EXPECT_EQ(trials[i].correct, expected[i]) << i;
    EXPECT_EQ(trials[i].comparison, schedule[i].comparison);
    correct += expected[i];
  }
  // Each comparison twice; (4.7) by hand for the totals.
  const Json& r = j["results"];
  ASSERT_EQ(r["comparisons"].size(), 4u);
  for (const auto& c : r["comparisons"]) EXPECT_EQ(c["n"], 2);
  const double m = double(correct) / trials.size();
  const double half = 1.96 * std::sqrt(m * (1 - m) / trials.size());
  EXPECT_NEAR(r["total_accuracy_estimate"]["mean_correct"].get<double>(), m, 1e-12);
  EXPECT_NEAR(r["total_accuracy_estimate"]["wald_95"][0].get<double>(), std::max(0.0, m - half), 1e-12);
  int counted = 0;
  for (const auto& row : r["confusion"]["counts"]) counted += row[0].get<int>() + row[1].get<int>();
  EXPECT_EQ(counted, int(trials.size()));
  test::expectInputError([&] { s.answer(msg(R"({"type":"psy_answer","trial":9,"softer_interval":1})")); }, "trial",
                         "complete");
  std::filesystem::remove_all(dir);
}

TEST(PsychophysicsSession, RankingConfusionMatrixFromTheFile) {
  const std::string dir = tempDir("ranking");
  PsychophysicsSession s(dir);
  Json j = s.start(msg(R"({"type":"psy_start","mode":"ranking","subject":"s2","repetitions":2,"seed":5})"), "t");
  ASSERT_EQ(j["trials"], 2);
  const auto schedule = psy::rankingSchedule({"s2"}, 2, 5);
  for (int p = 0; p < 5; ++p) EXPECT_EQ(j["trial"]["presentation"][p], psy::specimenLabel(schedule[0].presentation[p]));
  // Trial 1 right; trial 2 with SS1 and SS2 swapped.
  j = s.answer(msg(R"({"type":"psy_answer","trial":1,"ranking":["SS1","SS2","SS3","SS4","SS5"]})"));
  j = s.answer(msg(R"({"type":"psy_answer","trial":2,"ranking":["SS2","SS1","SS3","SS4","SS5"]})"));
  ASSERT_TRUE(j["complete"].get<bool>());
  const Json& r = j["results"];
  EXPECT_EQ(r["confusion"][0][0], 1);
  EXPECT_EQ(r["confusion"][0][1], 1);
  EXPECT_EQ(r["confusion"][1][0], 1);
  EXPECT_EQ(r["confusion"][2][2], 2);
  EXPECT_NEAR(r["total_accuracy"].get<double>(), 0.8, 1e-12);
  EXPECT_NEAR(r["relative_accuracy_estimate"][0]["mean_correct"].get<double>(), 0.5, 1e-12);
  const auto back = psy::readRankingResponses(j["csv"].get<std::string>());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].ranked_as[0], 1);
  EXPECT_EQ(back[1].ranked_as[1], 0);
  std::filesystem::remove_all(dir);
}

TEST(PsychophysicsSession, UnwritableDirectoryIsAnErrorAndNoSession) {
  PsychophysicsSession s("/proc/bioaware-no-such-dir");  // nobody, not even root, creates this
  test::expectInputError([&] { s.start(msg(R"({"type":"psy_start","mode":"ranking","subject":"s"})"), "t"); },
                         "/proc/bioaware-no-such-dir", "cannot create");
  EXPECT_TRUE(s.json()["mode"].is_null());
  test::expectInputError([&] { s.answer(msg(R"({"type":"psy_answer","trial":1,"softer_interval":1})")); }, "trial",
                         "no psychophysics session");
}
