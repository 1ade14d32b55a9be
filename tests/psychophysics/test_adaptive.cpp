// Staircases and QUEST: their rules step by step, convergence to the target percentage with the
// simulated observer over seeded runs, and adaptive sessions that resume byte for byte.
#include "bioaware/psychophysics/adaptive.hpp"
#include "bioaware/psychophysics/json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <filesystem>

#include "bioaware/core/csv.hpp"
#include "bioaware/psychophysics/adaptive_session.hpp"
#include "bioaware/psychophysics/psychometric_fit.hpp"
#include "file_text.hpp"
#include "test_util.hpp"

using namespace bioaware::psychophysics;

namespace {

std::string tempFile(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("bioaware_adaptive_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::filesystem::remove(p);
  return p.string();
}

constexpr double kSS3 = 118.0;

}  // namespace

TEST(Staircase, OneUpTwoDownStepsAndReversalsByHand) {
  StaircaseConfig c;
  c.down = 2;
  c.start = 10;
  c.steps = {2, 1};  // linear: 2 until the first reversal, then 1
  c.log_steps = false;
  c.min = 0.5;
  c.max = 100;
  Staircase s(c);
  EXPECT_NEAR(s.targetProbability(), 1 / std::sqrt(2.0), 1e-15);
  const bool answers[] = {true, true, true, true, false, true, true, false};
  // 10 ->(2 correct) 8 ->(2 correct) 6 ->(wrong: reversal at 6) 7 ->(2 correct: reversal at 7) 6 ->(wrong: reversal at 6) 7
  const double expected[] = {10, 10, 8, 8, 6, 7, 7, 6, 7};
  for (int i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(s.next(), expected[i]) << i;
    s.update(s.next(), answers[i]);
  }
  EXPECT_DOUBLE_EQ(s.next(), expected[8]);
  ASSERT_EQ(s.reversals().size(), 3u);
  EXPECT_DOUBLE_EQ(s.reversals()[0], 6);
  EXPECT_DOUBLE_EQ(s.reversals()[1], 7);
  EXPECT_DOUBLE_EQ(s.reversals()[2], 6);
  EXPECT_NEAR(s.threshold(), 19.0 / 3, 1e-15);
  EXPECT_EQ(s.name(), "staircase-1u2d");
}

TEST(Staircase, StopsAfterKReversalsAndStaysInRange) {
  StaircaseConfig c;
  c.down = 3;
  c.stop_reversals = 4;
  c.start = 1.0;
  c.min = 1.0;
  Staircase s(c);
  int trials = 0;
  while (!s.finished()) {
    s.update(s.next(), trials % 4 != 3);  // 3 right then 1 wrong: a reversal each way
    EXPECT_GE(s.next(), 1.0);
    ++trials;
  }
  EXPECT_EQ(s.reversals().size(), 4u);
  EXPECT_EQ(s.name(), "staircase-1u3d");
}

TEST(Staircase, ConvergesToItsTargetPercentageWithTheSimulatedObserver) {
  // 60 seeded runs per rule with the Weber observer (w = 0.1) on stiffer comparisons than
  // SS3: the observer's true P(correct) at each run's estimate (mean of the last 8 of 16
  // reversals) averages to the rule's target, 70.7 % (1-up-2-down) and 79.4 % (1-up-3-down).
  WeberObserver observer;
  observer.weber_fraction = 0.1;
  for (int down : {2, 3}) {
    double mean_p = 0;
    const int runs = 60;
    for (int r = 0; r < runs; ++r) {
      StaircaseConfig c;
      c.down = down;
      c.stop_reversals = 16;
      c.steps = {0.2, 0.1, 0.05};
      auto s = std::make_shared<Staircase>(c);
      std::mt19937_64 rng(100 * down + r);
      while (!s->finished()) s->update(s->next(), simulateDiscrimination(observer, kSS3, kSS3 + s->next(), rng));
      mean_p += discriminationProbability(observer, kSS3, kSS3 + s->threshold()) / runs;
    }
    const double target = std::pow(0.5, 1.0 / down);
    EXPECT_NEAR(mean_p, target, 0.03) << "1-up-" << down << "-down";
  }
}

TEST(Quest, ThresholdOffsetAndOneBayesUpdateByHand) {
  QuestConfig c;
  Quest q(c);
  // P(T) = p_threshold at x = T for any T.
  EXPECT_NEAR(q.probabilityCorrect(0.7, 0.7), c.p_threshold, 1e-12);
  EXPECT_NEAR(q.probabilityCorrect(-1.0, -1.0), c.p_threshold, 1e-12);
  // Far above threshold P -> 1 - delta (1 - gamma); far below -> gamma (1 - delta) + delta gamma.
  EXPECT_NEAR(q.probabilityCorrect(3.0, 0.0), 1 - c.delta + c.delta * c.gamma, 1e-9);
  EXPECT_NEAR(q.probabilityCorrect(-3.0, 0.0), c.delta * c.gamma + (1 - c.delta) * c.gamma, 1e-9);
  EXPECT_NEAR(q.mean(), c.t_guess, 1e-9);  // symmetric Gaussian prior on a symmetric grid
  EXPECT_NEAR(q.sd(), c.t_guess_sd, 1e-3);
  // One correct answer at x: posterior mean = sum t prior(t) P(x|t) / sum prior(t) P(x|t).
  const double x = 1.0;
  double w = 0, s = 0;
  const int n = static_cast<int>(std::lround(c.range / c.grain));
  for (int i = 0; i <= n; ++i) {
    const double t = c.t_guess + (i - n / 2) * c.grain;
    const double p = std::exp(-0.5 * std::pow((t - c.t_guess) / c.t_guess_sd, 2)) * q.probabilityCorrect(x, t);
    w += p;
    s += p * t;
  }
  q.update(std::pow(10.0, x), true);
  EXPECT_NEAR(q.mean(), s / w, 1e-12);
  EXPECT_LT(q.mean(), c.t_guess);  // right at a low stimulus: the threshold is likely lower
}

TEST(Quest, FindsTheThresholdOfAnObserverOfItsOwnModel) {
  // 40 seeded runs, 64 trials each, of an observer that answers with QUEST's own Weibull at a
  // true log10 threshold 1.1: the posterior mean lands within 0.15 of it in >= 90 % of the runs.
  QuestConfig c;
  c.trials = 64;
  int close = 0;
  const double T = 1.1;
  for (int r = 0; r < 40; ++r) {
    Quest q(c);
    std::mt19937_64 rng(700 + r);
    while (!q.finished()) {
      const double x = q.next();
      q.update(x, std::bernoulli_distribution(q.probabilityCorrect(std::log10(x), T))(rng));
    }
    close += std::abs(q.mean() - T) < 0.15;
    const auto summary = q.summary();
    ASSERT_TRUE(summary.threshold_ci95.has_value());
    EXPECT_LT(summary.threshold_ci95->lower, summary.threshold_ci95->upper);
    EXPECT_NEAR(summary.threshold, std::pow(10.0, q.mean()), 1e-12);
    EXPECT_FALSE(summary.reversals.has_value());
  }
  EXPECT_GE(close, 36);
}

TEST(AdaptiveSession, ResumedSessionWritesTheSameFileAndFeedsTheFit) {
  WeberObserver observer;
  observer.weber_fraction = 0.1;
  for (const char* name : {"staircase-1u2d", "staircase-1u3d", "quest"}) {
    const std::string whole = tempFile(std::string(name) + "_whole.csv");
    const std::string parts = tempFile(std::string(name) + "_parts.csv");
    {
      std::shared_ptr<AdaptiveProcedure> p = makeProcedure(name, "--protocol");
      const auto st = runSession(adaptivePlan(p, "S01", kSS3, 9), whole, adaptiveObserverResponder(p, observer, kSS3, 9));
      EXPECT_TRUE(st.complete);
      EXPECT_TRUE(p->finished());
    }
    for (int stop : {7, 11, 1000}) {  // interrupted twice, then run to the end
      std::shared_ptr<AdaptiveProcedure> p = makeProcedure(name, "--protocol");
      auto respond = adaptiveObserverResponder(p, observer, kSS3, 9);
      int answered = 0;
      runSession(adaptivePlan(p, "S01", kSS3, 9), parts, [&](std::size_t i) -> std::optional<std::vector<std::vector<std::string>>> {
        if (answered++ >= stop) return std::nullopt;
        return respond(i);
      });
    }
    EXPECT_EQ(bioaware::test::fileText(whole), bioaware::test::fileText(parts)) << name;
    // The file is an input of `psychophysics fit`: a 2AFC Weibull fit of the stiffness difference.
    PsychometricModel model;
    const auto levels = stimulusLevels(bioaware::CsvTable::read(whole), model);
    EXPECT_GE(levels.size(), 3u);
    // Another procedure's file is refused, not overwritten.
    std::shared_ptr<AdaptiveProcedure> other = makeProcedure(std::string(name) == "quest" ? "staircase-1u2d" : "quest", "x");
    bioaware::test::expectInputError(
        [&] { runSession(adaptivePlan(other, "S01", kSS3, 9), whole, adaptiveObserverResponder(other, observer, kSS3, 9)); },
        whole + ":2", "another session");
  }
  bioaware::test::expectInputError([] { makeProcedure("staircase-2u1d", "--protocol"); }, "--protocol", "'staircase-2u1d'");
}

TEST(Adaptive, SummariesAndTheirJson) {
  // The `procedure` object of `psychophysics simulate`: each procedure's own fields.
  Staircase st(StaircaseConfig{});
  for (bool correct : {true, true, false, true, true, false, false}) st.update(st.next(), correct);
  const auto s = st.summary();
  EXPECT_EQ(s.procedure, "staircase-1u2d");
  EXPECT_EQ(s.trials, 7);
  ASSERT_TRUE(s.reversals.has_value());
  EXPECT_EQ(*s.reversals, st.reversals());
  EXPECT_DOUBLE_EQ(s.target_p, std::sqrt(0.5));
  const auto j = toJson(s);
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"procedure", "trials", "reversals", "threshold", "target_p", "finished"}));
  Quest q(QuestConfig{});
  keys.clear();
  const auto jq = toJson(q.summary());
  for (auto it = jq.begin(); it != jq.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"procedure", "trials", "threshold", "log10_threshold_mean",
                                            "log10_threshold_sd", "threshold_ci95", "target_p", "finished"}));
  // Before any reversal a staircase has no threshold: null.
  EXPECT_TRUE(toJson(Staircase(StaircaseConfig{}).summary())["threshold"].is_null());
}

TEST(Adaptive, ConfigurationsOutsideTheirDomainNameTheField) {
  using bioaware::test::expectInputError;
  auto staircase = [](auto edit) {
    StaircaseConfig c;
    edit(c);
    Staircase s(c);
  };
  expectInputError([&] { staircase([](StaircaseConfig& c) { c.down = 0; }); }, "down", "0");
  expectInputError([&] { staircase([](StaircaseConfig& c) { c.steps.clear(); }); }, "steps", "at least one");
  expectInputError([&] { staircase([](StaircaseConfig& c) { c.steps = {0.2, -0.1}; }); }, "steps[1]", "-0.1");
  expectInputError([&] { staircase([](StaircaseConfig& c) { c.min = 300; }); }, "min", "300");
  expectInputError([&] { staircase([](StaircaseConfig& c) { c.min = 0; }); }, "min", "log steps");
  expectInputError([&] { staircase([](StaircaseConfig& c) { c.start = NAN; }); }, "start", "nan");
  expectInputError([&] { staircase([](StaircaseConfig& c) { c.stop_reversals = 0; }); }, "stop_reversals", "0");
  expectInputError([&] { staircase([](StaircaseConfig& c) { c.max_trials = -3; }); }, "max_trials", "-3");
  expectInputError([&] { staircase([](StaircaseConfig& c) { c.estimate_reversals = 0; }); }, "estimate_reversals", "0");
  Staircase st(StaircaseConfig{});
  expectInputError([&] { st.update(-1.0, true); }, "stimulus", "-1");
  auto quest = [](auto edit) {
    QuestConfig c;
    edit(c);
    Quest q(c);
  };
  expectInputError([&] { quest([](QuestConfig& c) { c.t_guess_sd = 0; }); }, "t_guess_sd", "0");
  expectInputError([&] { quest([](QuestConfig& c) { c.grain = 1e-9; }); }, "range", "1000000");
  expectInputError([&] { quest([](QuestConfig& c) { c.gamma = 1; }); }, "gamma", "1");
  expectInputError([&] { quest([](QuestConfig& c) { c.delta = -0.1; }); }, "delta", "-0.1");
  expectInputError([&] { quest([](QuestConfig& c) { c.beta = 0; }); }, "beta", "0");
  expectInputError([&] { quest([](QuestConfig& c) { c.p_threshold = 0.4; }); }, "p_threshold", "0.4");
  expectInputError([&] { quest([](QuestConfig& c) { c.trials = 0; }); }, "trials", "0");
  expectInputError([&] { quest([](QuestConfig& c) { c.min = 0; }); }, "min", "0");
  Quest q(QuestConfig{});
  expectInputError([&] { q.update(0.0, true); }, "stimulus", "0");
}
