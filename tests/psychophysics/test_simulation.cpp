// Simulated sessions (`psychophysics simulate` as a library call): every protocol to its end,
// interrupted and resumed to the same file, the answers against the observer's closed form,
// the request's fields checked.
#include "bioaware/psychophysics/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bioaware/psychophysics/json.hpp"
#include "bioaware/psychophysics/observer.hpp"
#include "bioaware/psychophysics/responses.hpp"
#include "file_text.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::psychophysics;

namespace {

std::string sessionPath(const std::string& name) {
  const std::string p = ::testing::TempDir() + "/bioaware_simulation_" + name;
  std::filesystem::remove(p);
  return p;
}

}  // namespace

TEST(Simulation, EveryProtocolRunsAndResumesToTheSameFile) {
  for (Protocol p : {Protocol::Pairwise, Protocol::Ranking, Protocol::Staircase1u2d, Protocol::Staircase1u3d,
                     Protocol::Quest}) {
    SimulationRequest r;
    r.protocol = p;
    r.subjects = 3;
    r.repetitions = 2;
    r.seed = 5;
    r.out = sessionPath(toString(p) + "_whole.csv");
    const auto whole = simulateSession(r);
    EXPECT_TRUE(whole.complete) << toString(p);
    EXPECT_EQ(whole.resumed_trials, 0u);
    const bool adaptive = p != Protocol::Pairwise && p != Protocol::Ranking;
    EXPECT_EQ(whole.planned_trials.has_value(), !adaptive);
    EXPECT_EQ(whole.procedure.has_value(), adaptive);
    if (p == Protocol::Pairwise) EXPECT_EQ(*whole.planned_trials, 3u * 2u * 4u);
    if (p == Protocol::Ranking) EXPECT_EQ(*whole.planned_trials, 3u * 2u);
    if (adaptive) {
      EXPECT_EQ(whole.procedure->procedure, toString(p));
      EXPECT_TRUE(whole.procedure->finished);
      EXPECT_EQ(static_cast<std::size_t>(whole.procedure->trials), whole.new_trials);
    }
    // Stopped after 5 trials, then resumed: byte for byte the uninterrupted file.
    r.out = sessionPath(toString(p) + "_parts.csv");
    r.stop_after = 5;
    const auto first = simulateSession(r);
    EXPECT_FALSE(first.complete);
    EXPECT_EQ(first.new_trials, 5u);
    r.stop_after.reset();
    const auto rest = simulateSession(r);
    EXPECT_EQ(rest.resumed_trials, 5u);
    EXPECT_EQ(rest.resumed_trials + rest.new_trials, whole.new_trials);
    EXPECT_EQ(test::fileText(whole.file), test::fileText(rest.file)) << toString(p);
    const auto j = toJson(rest);
    EXPECT_EQ(j["protocol"], toString(p));
    EXPECT_EQ(j["file"], r.out);
    EXPECT_EQ(j["planned_trials"].is_null(), adaptive);
    EXPECT_EQ(j.contains("procedure"), adaptive);
  }
}

TEST(Simulation, PairwiseAnswersFollowTheObserversClosedForm) {
  // 100 subjects x 5 repetitions: 500 answers per comparison; the fraction correct lies within
  // 4 binomial standard deviations of Phi(|ln k_c - ln k_s| / (sqrt 2 w)).
  SimulationRequest r;
  r.subjects = 100;
  r.repetitions = 5;
  r.weber_fraction = 0.15;
  r.seed = 17;
  r.out = sessionPath("closed_form.csv");
  ASSERT_TRUE(simulateSession(r).complete);
  WeberObserver o;
  o.weber_fraction = r.weber_fraction;
  const auto analysis = analyzePairwise(readPairwiseResponses(r.out));
  ASSERT_EQ(analysis.comparisons.size(), 4u);
  for (const auto& c : analysis.comparisons) {
    EXPECT_EQ(c.n, 500u);
    const double p = pairwiseCorrectProbability(o, c.comparison, kStandard);
    EXPECT_NEAR(c.mean_correct, p, 4.0 * std::sqrt(p * (1 - p) / 500) + 1e-9) << specimenLabel(c.comparison);
  }
}

TEST(Simulation, RequestFieldsOutsideTheirDomainAreNamed) {
  using test::expectInputError;
  auto run = [](auto edit) {
    SimulationRequest r;
    r.out = sessionPath("bad.csv");
    edit(r);
    simulateSession(r);
  };
  expectInputError([&] { run([](SimulationRequest& r) { r.subjects = 0; }); }, "subjects", "1..999");
  expectInputError([&] { run([](SimulationRequest& r) { r.subjects = 1000; }); }, "subjects", "1000");
  expectInputError([&] { run([](SimulationRequest& r) { r.repetitions = -1; }); }, "repetitions", "-1");
  expectInputError([&] { run([](SimulationRequest& r) { r.repetitions = 2147483647; }); }, "repetitions", "10000");
  expectInputError([&] { run([](SimulationRequest& r) { r.weber_fraction = NAN; }); }, "weber_fraction", "nan");
  expectInputError([&] { run([](SimulationRequest& r) { r.weber_fraction = INFINITY; }); }, "weber_fraction", "inf");
  expectInputError([&] { run([](SimulationRequest& r) { r.stop_after = -2; }); }, "stop_after", "-2");
  expectInputError([&] { run([](SimulationRequest& r) { r.out.clear(); }); }, "out", "path");
  expectInputError([] { parseProtocol("staircase", "--protocol"); }, "--protocol", "'staircase'");
  for (Protocol p : {Protocol::Pairwise, Protocol::Ranking, Protocol::Staircase1u2d, Protocol::Staircase1u3d,
                     Protocol::Quest})
    EXPECT_EQ(parseProtocol(toString(p), "x"), p);
}
