// The psignifit sigmoids against psignifit's closed forms, their width and threshold
// definitions checked by bisection, inverses, and the parsing of names.
#include "bioaware/psychophysics/psychometric.hpp"
#include "bioaware/psychophysics/intervals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sigmoids.hpp"
#include "test_util.hpp"

using namespace bioaware::psychophysics;

namespace {

double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

/// The x in [lo, hi] with f(x) = target for an increasing f, by bisection.
double solve(const std::function<double(double)>& f, double target, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST(Psychometric, SigmoidsArePsignifitsClosedForms) {
  const double a = 0.05, m = 1.3, w = 0.7;
  const double Phiinv95 = 1.6448536269514722;  // Phi^-1(0.95)
  for (double pc : {0.5, 0.75, 0.3}) {
    PsychometricModel model;
    model.threshold_pc = pc;
    const double zpc = normalQuantile(pc);
    for (double x : {-0.4, 0.2, 1.1, 1.3, 1.9, 3.0}) {
      model.sigmoid = Sigmoid::Norm;
      EXPECT_NEAR(sigmoidF(model, x, m, w), Phi(2 * Phiinv95 * (x - m) / w + zpc), 1e-14);
      model.sigmoid = Sigmoid::Logistic;
      EXPECT_NEAR(sigmoidF(model, x, m, w), 1 / (1 + std::exp(-2 * std::log(1 / a - 1) * (x - m) / w + std::log(1 / pc - 1))), 1e-14);
      model.sigmoid = Sigmoid::Gumbel;
      const double Cg = std::log(-std::log(a)) - std::log(-std::log(1 - a));
      EXPECT_NEAR(sigmoidF(model, x, m, w), 1 - std::exp(-std::exp(Cg * (x - m) / w + std::log(-std::log(1 - pc)))), 1e-14);
      model.sigmoid = Sigmoid::ReverseGumbel;
      const double Cr = std::log(-std::log(1 - a)) - std::log(-std::log(a));
      EXPECT_NEAR(sigmoidF(model, x, m, w), std::exp(-std::exp(Cr * (x - m) / w + std::log(-std::log(pc)))), 1e-14);
      model.sigmoid = Sigmoid::TDist;  // Cauchy: t with 1 dof, quantile tan(pi (p - 1/2))
      const double Ct = 2 * std::tan(M_PI * (0.5 - a));
      EXPECT_NEAR(sigmoidF(model, x, m, w), 0.5 + std::atan(Ct * (x - m) / w + std::tan(M_PI * (pc - 0.5))) / M_PI, 1e-14);
      if (x > 0) {
        model.sigmoid = Sigmoid::Weibull;  // gumbel on ln x
        EXPECT_NEAR(sigmoidF(model, x, m, w),
                    1 - std::exp(-std::exp(Cg * (std::log(x) - m) / w + std::log(-std::log(1 - pc)))), 1e-14);
        model.sigmoid = Sigmoid::LogNormal;
        EXPECT_NEAR(sigmoidF(model, x, m, w), Phi(2 * Phiinv95 * (std::log(x) - m) / w + zpc), 1e-14);
      }
    }
  }
}

TEST(Psychometric, WeibullIsTheClassicalWeibullInItsScaleAndShape) {
  // 1 - exp(-(x/s)^k) is gumbel on ln x: k = C / w, ln s = m - w ln(-ln(1 - pc)) / C.
  PsychometricModel model;
  model.sigmoid = Sigmoid::Weibull;
  const double m = std::log(2.0), w = 0.8;
  const double C = std::log(-std::log(0.05)) - std::log(-std::log(0.95));
  const double k = C / w, scale = std::exp(m - w * std::log(-std::log(0.5)) / C);
  for (double x : {0.3, 1.0, 2.0, 5.0}) EXPECT_NEAR(sigmoidF(model, x, m, w), 1 - std::exp(-std::pow(x / scale, k)), 1e-13);
  EXPECT_EQ(sigmoidF(model, 0.0, m, w), 0.0);
  EXPECT_EQ(sigmoidF(model, -1.0, m, w), 0.0);
}

TEST(Psychometric, ThresholdAndWidthDefinitionsHoldForEverySigmoid) {
  // Found by bisection on F itself: F(m) = pc, and F^-1(1 - alpha) - F^-1(alpha) = w.
  for (Sigmoid s : kAllSigmoids) {
    for (double pc : {0.5, 0.8}) {
      PsychometricModel model;
      model.sigmoid = s;
      model.threshold_pc = pc;
      const double m = 0.6, w = 0.45;
      const bool log_s = usesLogStimulus(s);
      auto F = [&](double t) { return sigmoidF(model, log_s ? std::exp(t) : t, m, w); };  // t = s
      EXPECT_NEAR(F(m), pc, 1e-12) << toString(s);
      const double lo = solve(F, 0.05, m - 100, m + 100), hi = solve(F, 0.95, m - 100, m + 100);
      EXPECT_NEAR(hi - lo, w, 1e-9) << toString(s) << " pc " << pc;
    }
  }
}

TEST(Psychometric, PsiAndItsInverse) {
  for (Sigmoid s : kAllSigmoids) {
    PsychometricModel model;
    model.sigmoid = s;
    PsychometricParams p{0.4, 0.9, 0.03, 0.0};
    for (const char* e : {"2afc", "nafc:4", "yesno", "equal-asymptote"}) {
      parseExperiment(e, "--experiment", model);
      p.guess = 0.1;
      const double g = guessOf(model, p);
      for (double pc : {g + 0.01, 0.5 * (1 + g - p.lapse), 0.96}) {
        const double x = psychometricInverse(model, p, pc);
        EXPECT_NEAR(psychometric(model, p, x), pc, 1e-11) << toString(s) << " " << e;
      }
      EXPECT_TRUE(std::isnan(psychometricInverse(model, p, g)));                // the guess rate: never crossed
      EXPECT_TRUE(std::isnan(psychometricInverse(model, p, 1 - p.lapse + 1e-9)));
    }
  }
  PsychometricModel model;
  parseExperiment("nafc:4", "--experiment", model);
  EXPECT_DOUBLE_EQ(guessOf(model, {}), 0.25);
  parseExperiment("equal-asymptote", "--experiment", model);
  EXPECT_DOUBLE_EQ(guessOf(model, {0, 1, 0.07, 0.3}), 0.07);
}

TEST(Psychometric, NamesParseAndBadNamesAreRefused) {
  using bioaware::test::expectInputError;
  for (Sigmoid s : kAllSigmoids) EXPECT_EQ(parseSigmoid(toString(s), "--sigmoid"), s);
  PsychometricModel m;
  for (const char* e : {"2afc", "nafc:3", "yesno", "equal-asymptote"}) {
    parseExperiment(e, "--experiment", m);
    EXPECT_EQ(experimentName(m), e);
  }
  expectInputError([] { parseSigmoid("probit", "--sigmoid"); }, "--sigmoid", "'probit'");
  expectInputError([&] { parseExperiment("nafc:1", "--experiment", m); }, "--experiment", "'nafc:1'");
  expectInputError([&] { parseExperiment("nafc:x", "--experiment", m); }, "--experiment", "'nafc:x'");
  expectInputError([&] { parseExperiment("3afc", "--experiment", m); }, "--experiment", "'3afc'");
}
