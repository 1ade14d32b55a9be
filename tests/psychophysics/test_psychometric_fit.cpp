// The ML fit: recovery of known parameters, the optimum checked by finite differences of the
// deviance, the deviance's closed form, bootstrap intervals and their coverage, bad data.
#include "bioaware/psychophysics/psychometric_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bioaware/core/csv.hpp"
#include "bioaware/psychophysics/json.hpp"
#include "sigmoids.hpp"
#include "test_util.hpp"

using namespace bioaware::psychophysics;

namespace {

PsychometricModel makeModel(Sigmoid s, const char* experiment) {
  PsychometricModel m;
  m.sigmoid = s;
  parseExperiment(experiment, "--experiment", m);
  return m;
}

/// True parameters for an experiment type: threshold 1 and width 1 in s (= x or ln x).
PsychometricParams truth(const PsychometricModel& m) {
  PsychometricParams p{1.0, 1.0, 0.02, 0.0};
  if (m.experiment == ExperimentType::YesNo) p.guess = 0.1;
  p.guess = guessOf(m, p);
  return p;
}

/// 10 levels from the function's rise to its asymptote (s from m - 0.8 w to m + 1.3 w), n trials each.
std::vector<StimulusLevel> simulate(const PsychometricModel& m, const PsychometricParams& p, std::size_t n,
                                    std::mt19937_64& rng, bool expected = false) {
  std::vector<StimulusLevel> out;
  for (int i = 0; i < 10; ++i) {
    const double s = p.threshold + p.width * (-0.8 + 2.1 * i / 9.0);
    const double x = usesLogStimulus(m.sigmoid) ? std::exp(s) : s;
    const double psi = psychometric(m, p, x);
    StimulusLevel l{x, 0, n};
    l.n_correct = expected ? static_cast<std::size_t>(std::lround(psi * n))
                           : static_cast<std::size_t>(std::binomial_distribution<long long>(n, psi)(rng));
    out.push_back(l);
  }
  return out;
}

constexpr const char* kExperiments[] = {"2afc", "nafc:4", "yesno", "equal-asymptote"};

}  // namespace

TEST(PsychometricFit, DevianceIsTheSaturatedLikelihoodRatio) {
  const auto m = makeModel(Sigmoid::Logistic, "2afc");
  const PsychometricParams p{0.0, 2.0, 0.0, 0.5};
  std::vector<StimulusLevel> levels = {{-1, 6, 10}, {0, 8, 10}, {1, 10, 10}};
  double d = 0;
  for (const auto& l : levels) {
    const double psi = psychometric(m, p, l.stimulus), k = l.n_correct, n = l.n_total;
    d += 2 * (k * std::log(k / (n * psi)) + (n > k ? (n - k) * std::log((n - k) / (n * (1 - psi))) : 0.0));
  }
  EXPECT_NEAR(deviance(m, p, levels), d, 1e-12);
  // Data exactly on the function: deviance 0.
  for (auto& l : levels) {
    l.n_total = 1000000;
    l.n_correct = static_cast<std::size_t>(psychometric(m, p, l.stimulus) * 1e6);
  }
  EXPECT_LT(deviance(m, p, levels), 1e-5);
}

TEST(PsychometricFit, RecoversKnownParametersFromLargeSamples) {
  // Expected counts at 20000 trials a level: the ML estimate is the truth to ~1e-3.
  std::mt19937_64 rng(1);
  for (Sigmoid s : kAllSigmoids) {
    for (const char* e : kExperiments) {
      const auto m = makeModel(s, e);
      const auto p = truth(m);
      const auto levels = simulate(m, p, 20000, rng, true);
      const auto fit = fitMaximumLikelihood(m, levels, fitBounds(m, levels));
      EXPECT_NEAR(fit.threshold, p.threshold, 5e-3) << toString(s) << " " << e;
      EXPECT_NEAR(fit.width, p.width, 1e-2) << toString(s) << " " << e;
      EXPECT_NEAR(fit.lapse, p.lapse, 3e-3) << toString(s) << " " << e;
      EXPECT_NEAR(guessOf(m, fit), p.guess, 3e-3) << toString(s) << " " << e;
    }
  }
}

TEST(PsychometricFit, TheOptimumIsStationaryByFiniteDifferences) {
  // The analytic gradient drives NLopt; at an interior optimum every central difference of
  // the deviance vanishes (to the step's order), an independent check of that gradient.
  std::mt19937_64 rng(7);
  for (Sigmoid s : {Sigmoid::Norm, Sigmoid::Gumbel, Sigmoid::ReverseGumbel, Sigmoid::Weibull, Sigmoid::TDist}) {
    for (const char* e : {"2afc", "yesno", "equal-asymptote"}) {
      const auto m = makeModel(s, e);
      const auto levels = simulate(m, truth(m), 200, rng);
      const auto bounds = fitBounds(m, levels);
      const auto p = fitMaximumLikelihood(m, levels, bounds);
      const double h = 1e-5;
      auto dev = [&](PsychometricParams q) { return deviance(m, q, levels); };
      auto check = [&](double PsychometricParams::*field, bool interior) {
        if (!interior) return;
        PsychometricParams a = p, b = p;
        a.*field += h;
        b.*field -= h;
        EXPECT_NEAR((dev(a) - dev(b)) / (2 * h), 0.0, 2e-3) << toString(s) << " " << e;
      };
      check(&PsychometricParams::threshold, p.threshold > bounds.threshold_lo + 1e-3 && p.threshold < bounds.threshold_hi - 1e-3);
      check(&PsychometricParams::width, p.width > bounds.width_lo * 1.001 && p.width < bounds.width_hi * 0.999);
      if (m.experiment != ExperimentType::EqualAsymptote) check(&PsychometricParams::lapse, p.lapse > 1e-4);
      if (m.experiment == ExperimentType::YesNo) check(&PsychometricParams::guess, p.guess > 1e-4);
      // And no neighbour on a coarse ring is better.
      for (double dm : {-0.02, 0.02})
        for (double dw : {-0.02, 0.02}) {
          PsychometricParams q = p;
          q.threshold += dm;
          q.width += dw;
          EXPECT_GE(dev(q), dev(p) - 1e-9);
        }
    }
  }
}

TEST(PsychometricFit, BootstrapIsSeededAndBracketsTheEstimate) {
  std::mt19937_64 rng(3);
  const auto m = makeModel(Sigmoid::Weibull, "2afc");
  const auto levels = simulate(m, truth(m), 40, rng);
  FitOptions o;
  o.bootstrap_samples = 199;
  o.seed = 11;
  const auto a = fitPsychometric(m, levels, o);
  const auto b = fitPsychometric(m, levels, o);
  EXPECT_EQ(a.bootstrap_ci.threshold.lower, b.bootstrap_ci.threshold.lower);
  EXPECT_EQ(a.gof_p, b.gof_p);
  o.seed = 12;
  const auto c = fitPsychometric(m, levels, o);
  EXPECT_NE(a.bootstrap_ci.threshold.lower, c.bootstrap_ci.threshold.lower);
  EXPECT_EQ(a.profile_ci.threshold.lower, c.profile_ci.threshold.lower);  // the profile needs no samples
  for (const auto& i : {a.bootstrap_ci, a.profile_ci}) {
    EXPECT_LT(i.threshold.lower, a.threshold);
    EXPECT_GT(i.threshold.upper, a.threshold);
    EXPECT_LT(i.width.lower, a.width);
    EXPECT_GT(i.width.upper, a.width);
    EXPECT_LE(i.lapse.lower, a.lapse);
    EXPECT_GE(i.lapse.upper, a.lapse);
  }
  EXPECT_GT(a.gof_p, 0.0);
  EXPECT_LE(a.gof_p, 1.0);
  // JND at 75 % correct: Psi(jnd) = 0.75, inside its interval.
  EXPECT_NEAR(psychometric(m, a.params(), a.jnd), 0.75, 1e-10);
  EXPECT_LT(a.jnd_stimulus_ci95.lower, a.jnd);
  EXPECT_GT(a.jnd_stimulus_ci95.upper, a.jnd);
  // The bootstrap's percentile intervals are reported when asked for.
  o.seed = 11;
  o.intervals = IntervalKind::Bootstrap;
  const auto d = fitPsychometric(m, levels, o);
  EXPECT_EQ(d.ci95.threshold.lower, a.bootstrap_ci.threshold.lower);
  EXPECT_EQ(a.ci95.threshold.lower, a.profile_ci.threshold.lower);
}

TEST(PsychometricFit, ProfileIntervalEndsRaiseTheDevianceByChiSquare) {
  // At each end of a profile interval the best deviance with that parameter held there is
  // the minimum + chi2_1(0.95) = 3.841 (refitted here by an independent coarse search over
  // the other parameters, so the check does not reuse the fit's own optimiser path).
  std::mt19937_64 rng(21);
  const auto m = makeModel(Sigmoid::Logistic, "2afc");
  const auto levels = simulate(m, truth(m), 60, rng);
  FitOptions o;
  o.bootstrap_samples = 0;
  const auto fit = fitPsychometric(m, levels, o);
  const auto b = fitBounds(m, levels);
  auto best_with_threshold = [&](double t) {
    double best = 1e300;
    for (int i = 0; i <= 400; ++i) {
      const double w = b.width_lo * std::pow(b.width_hi / b.width_lo, i / 400.0);
      for (int j = 0; j <= 100; ++j) best = std::min(best, deviance(m, {t, w, 0.002 * j, 0.5}, levels));
    }
    return best;
  };
  for (double end : {fit.profile_ci.threshold.lower, fit.profile_ci.threshold.upper}) {
    EXPECT_NEAR(best_with_threshold(end) - fit.deviance, 3.841, 0.1) << end;
  }
}

TEST(PsychometricFit, GoodnessOfFitRejectsDataTheModelCannotProduce) {
  // A non-monotonic pattern (high, low, high, ...) is far from every sigmoid: p small.
  const auto m = makeModel(Sigmoid::Logistic, "2afc");
  std::vector<StimulusLevel> levels;
  for (int i = 0; i < 8; ++i) levels.push_back({double(i), std::size_t(i % 2 ? 12 : 38), 40});
  FitOptions o;
  o.bootstrap_samples = 199;
  EXPECT_LT(fitPsychometric(m, levels, o).gof_p, 0.02);
}

TEST(PsychometricFit, CoverageOfTheReportedIntervalsQuick) {
  // The fast version of the coverage study of `bioaware reproduce psychophysics` (200 runs of
  // 10 levels x 100 trials, every sigmoid and experiment type): 40 seeded runs of 10 levels x
  // 40 trials for two sigmoids and experiment types, the profile-likelihood intervals the fit
  // reports. At 95 % nominal, 40 runs cover fewer than 33 times with probability < 2 %
  // (binomial), so >= 33 of 40 is required.
  for (auto [s, e] : {std::pair{Sigmoid::Weibull, "2afc"}, std::pair{Sigmoid::Norm, "yesno"}}) {
    const auto m = makeModel(s, e);
    const auto p = truth(m);
    int cover_m = 0, cover_w = 0, cover_l = 0;
    const int runs = 40;
    for (int r = 0; r < runs; ++r) {
      std::mt19937_64 rng(1000 + r);
      const auto levels = simulate(m, p, 40, rng);
      FitOptions o;
      o.bootstrap_samples = 0;  // profile intervals need no bootstrap
      const auto fit = fitPsychometric(m, levels, o);
      cover_m += fit.ci95.threshold.lower <= p.threshold && p.threshold <= fit.ci95.threshold.upper;
      cover_w += fit.ci95.width.lower <= p.width && p.width <= fit.ci95.width.upper;
      cover_l += fit.ci95.lapse.lower <= p.lapse && p.lapse <= fit.ci95.lapse.upper;
    }
    EXPECT_GE(cover_m, 33) << toString(s) << " " << e;
    EXPECT_GE(cover_w, 33) << toString(s) << " " << e;
    EXPECT_GE(cover_l, 33) << toString(s) << " " << e;
  }
}

TEST(PsychometricFit, PoolsTrialLevelRows) {
  const auto pooled = poolLevels({{2.0, 1, 1}, {1.0, 0, 1}, {2.0, 0, 1}, {1.0, 1, 1}, {1.0, 1, 1}, {3.0, 0, 0}});
  ASSERT_EQ(pooled.size(), 2u);
  EXPECT_EQ(pooled[0].stimulus, 1.0);
  EXPECT_EQ(pooled[0].n_correct, 2u);
  EXPECT_EQ(pooled[0].n_total, 3u);
  EXPECT_EQ(pooled[1].n_correct, 1u);
  EXPECT_EQ(pooled[1].n_total, 2u);
}

TEST(PsychometricFit, BadDataNamesLineAndColumn) {
  using bioaware::CsvTable;
  using bioaware::test::expectInputError;
  const auto weibull = makeModel(Sigmoid::Weibull, "2afc");
  const auto norm = makeModel(Sigmoid::Norm, "2afc");
  auto read = [](const std::string& text, const PsychometricModel& m) {
    return stimulusLevels(CsvTable::parse(text, "d.csv"), m);
  };
  const std::string head = "stimulus,n_correct,n_total\n";
  expectInputError([&] { read(head + "1,5,10\n2,11,10\n3,9,10\n", norm); }, "d.csv:3", "n_correct");
  expectInputError([&] { read(head + "1,5,10\n2,-1,10\n3,9,10\n", norm); }, "d.csv:3", "'-1'");
  expectInputError([&] { read(head + "1,5,10\n2,6,-4\n3,9,10\n", norm); }, "d.csv:3", "n_total");
  expectInputError([&] { read(head + "1,5,10\n2,2.5,10\n3,9,10\n", norm); }, "d.csv:3", "'2.5'");
  expectInputError([&] { read(head + "0,5,10\n2,6,10\n3,9,10\n", weibull); }, "d.csv:2", "stimulus > 0");
  expectInputError([&] { read(head + "1,5,10\n2,6,10\n1,9,10\n", norm); }, "d.csv", "at least 3");
  expectInputError([&] { read("x,n_correct,n_total\n1,5,10\n", norm); }, "d.csv", "stimulus");
  EXPECT_EQ(read(head + "-1,5,10\n2,6,10\n3,9,10\n", norm).size(), 3u);  // negative x fine for norm
}

TEST(PsychometricFit, UnitsOfThresholdWidthAndJnd) {
  // weibull works on ln x: threshold and width in ln(stimulus), threshold_stimulus = e^m with
  // F(e^m) = threshold_pc, the JND a stimulus; norm works on x: threshold_stimulus = m.
  std::mt19937_64 rng(5);
  for (Sigmoid s : {Sigmoid::Weibull, Sigmoid::Norm}) {
    const auto m = makeModel(s, "2afc");
    const auto levels = simulate(m, truth(m), 200, rng);
    FitOptions o;
    o.bootstrap_samples = 99;
    o.reference = 4.0;
    const auto fit = fitPsychometric(m, levels, o);
    const bool log_s = s == Sigmoid::Weibull;
    EXPECT_EQ(fit.parameter_unit, log_s ? ParameterUnit::LnStimulus : ParameterUnit::Stimulus);
    EXPECT_EQ(toString(fit.parameter_unit), log_s ? "ln_stimulus" : "stimulus");
    EXPECT_DOUBLE_EQ(fit.threshold_stimulus, log_s ? std::exp(fit.threshold) : fit.threshold);
    EXPECT_NEAR(sigmoidF(m, fit.threshold_stimulus, fit.threshold, fit.width), m.threshold_pc, 1e-12);
    EXPECT_DOUBLE_EQ(fit.threshold_stimulus_ci95.lower, log_s ? std::exp(fit.ci95.threshold.lower) : fit.ci95.threshold.lower);
    EXPECT_DOUBLE_EQ(fit.threshold_stimulus_ci95.upper, log_s ? std::exp(fit.ci95.threshold.upper) : fit.ci95.threshold.upper);
    EXPECT_EQ(fit.jnd_stimulus, fit.jnd);
    EXPECT_LT(fit.jnd_stimulus_ci95.lower, fit.jnd);
    EXPECT_GT(fit.jnd_stimulus_ci95.upper, fit.jnd);
    ASSERT_TRUE(fit.weber_fraction.has_value());
    EXPECT_DOUBLE_EQ(*fit.weber_fraction, fit.jnd / 4.0);
    // The JSON keys are the fields, the old ones first.
    const auto j = toJson(fit);
    std::vector<std::string> keys;
    for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"threshold", "width", "lapse", "guess", "deviance", "ci95", "gof_p", "jnd",
                                              "levels", "parameter_unit", "threshold_stimulus",
                                              "threshold_stimulus_ci95", "jnd_stimulus", "jnd_stimulus_ci95",
                                              "weber_fraction"}));
    EXPECT_EQ(j["parameter_unit"], toString(fit.parameter_unit));
    EXPECT_DOUBLE_EQ(j["levels"][3]["psi"].get<double>(), psychometric(m, fit.params(), levels[3].stimulus));
  }
}

TEST(PsychometricFit, OptionsAndLevelsOutsideTheirDomainNameTheField) {
  using bioaware::test::expectInputError;
  std::mt19937_64 rng(9);
  auto m = makeModel(Sigmoid::Weibull, "2afc");
  const auto levels = simulate(m, truth(m), 40, rng);
  auto fitWith = [&](auto edit) {
    FitOptions o;
    o.bootstrap_samples = 0;
    edit(o);
    fitPsychometric(m, levels, o);
  };
  expectInputError([&] { fitWith([](FitOptions& o) { o.ci_level = 1.0; }); }, "ci_level", "1");
  expectInputError([&] { fitWith([](FitOptions& o) { o.jnd_pc = NAN; }); }, "jnd_pc", "nan");
  expectInputError([&] { fitWith([](FitOptions& o) { o.bootstrap_samples = -1; }); }, "bootstrap_samples", "-1");
  expectInputError([&] { fitWith([](FitOptions& o) { o.bootstrap_samples = 100001; }); }, "bootstrap_samples", "100001");
  expectInputError([&] { fitWith([](FitOptions& o) { o.reference = 0.0; }); }, "reference", "0");
  expectInputError([&] { fitWith([](FitOptions& o) { o.reference = INFINITY; }); }, "reference", "inf");
  m.threshold_pc = 0.0;
  expectInputError([&] { fitWith([](FitOptions&) {}); }, "threshold_pc", "0");
  m.threshold_pc = 0.5;
  m.alternatives = 1;
  expectInputError([&] { fitWith([](FitOptions&) {}); }, "alternatives", "1");
  m.alternatives = 2;
  // Levels given directly, as Python gives them: each row checked, >= 3 distinct stimuli.
  auto bad = levels;
  bad[2].stimulus = -1.0;
  expectInputError([&] { fitPsychometric(m, bad); }, "stimulus[2]", "ln x");
  bad = levels;
  bad[4].n_correct = bad[4].n_total + 1;
  expectInputError([&] { fitPsychometric(m, bad); }, "n_correct[4]", "exceeds n_total");
  bad = levels;
  bad[1].stimulus = NAN;
  expectInputError([&] { pooledLevels(bad, makeModel(Sigmoid::Norm, "2afc")); }, "stimulus[1]", "finite");
  expectInputError([&] { fitPsychometric(m, {levels[0], levels[1], levels[1]}); }, "levels", "at least 3");
  expectInputError([&] { pooledLevels({levels[0], levels[0], levels[1]}, m); }, "levels", "got 2");
  bad = levels;
  bad[0].n_total = kMaxLevelTrials + 1;
  bad[0].n_correct = 0;
  expectInputError([&] { pooledLevels(bad, m); }, "n_total[0]", "1000000000000");
  // pooledLevels pools as the file reader does.
  const auto pooled = pooledLevels({{2.0, 1, 1}, {1.0, 0, 1}, {3.0, 1, 1}, {1.0, 1, 1}}, m);
  ASSERT_EQ(pooled.size(), 3u);
  EXPECT_EQ(pooled[0].n_total, 2u);
}
