// Wald (4.7), Wilson and the other binomial intervals against closed forms, published values
// (R's cards/prop.test/binom.test, Newcombe 1998), second computations and exact coverage.
#include "bioaware/psychophysics/intervals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "test_util.hpp"

using namespace bioaware::psychophysics;

TEST(Intervals, WaldIsTheThesisFormula) {
  // 18 of 30: m = 0.6, half-width 1.96 sqrt(0.24 / 30) = 0.175307...
  const auto w = waldInterval(18, 30);
  const double half = 1.96 * std::sqrt(0.6 * 0.4 / 30.0);
  EXPECT_NEAR(half, 0.1753077294359835, 1e-15);
  EXPECT_NEAR(w.lower, 0.6 - half, 1e-15);
  EXPECT_NEAR(w.upper, 0.6 + half, 1e-15);
}

TEST(Intervals, WaldDegeneratesAndIsClippedAtTheEnds) {
  auto w = waldInterval(0, 30);
  EXPECT_EQ(w.lower, 0.0);
  EXPECT_EQ(w.upper, 0.0);  // the known defect the Wilson interval repairs
  w = waldInterval(30, 30);
  EXPECT_EQ(w.lower, 1.0);
  EXPECT_EQ(w.upper, 1.0);
  w = waldInterval(29, 30);  // 0.9667 + 0.0642 > 1: clipped
  EXPECT_EQ(w.upper, 1.0);
  EXPECT_NEAR(w.lower, 29.0 / 30 - 1.96 * std::sqrt(29.0 / 30 * (1.0 / 30) / 30), 1e-15);
}

TEST(Intervals, WilsonAtZeroAndAllSuccesses) {
  const double z2 = kZ95 * kZ95;  // Wilson's z is the exact quantile by default
  for (std::size_t n : {1u, 5u, 30u, 36u, 1000u}) {
    const auto a = wilsonInterval(0, n);
    EXPECT_EQ(a.lower, 0.0);
    EXPECT_NEAR(a.upper, z2 / (n + z2), 1e-14) << n;
    const auto b = wilsonInterval(n, n);
    EXPECT_NEAR(b.lower, n / (n + z2), 1e-14) << n;
    EXPECT_EQ(b.upper, 1.0);
  }
}

TEST(Intervals, WilsonMatchesNewcombe1998) {
  // Newcombe, Stat. Med. 17:857 (1998), table I, method 3 (score, no continuity correction).
  auto w = wilsonInterval(81, 263);
  EXPECT_NEAR(w.lower, 0.2553, 5e-5);
  EXPECT_NEAR(w.upper, 0.3662, 5e-5);
  w = wilsonInterval(15, 148);
  EXPECT_NEAR(w.lower, 0.0624, 5e-5);
  EXPECT_NEAR(w.upper, 0.1605, 5e-5);
  w = wilsonInterval(0, 20);
  EXPECT_NEAR(w.upper, 0.1611, 5e-5);
}

TEST(Intervals, WilsonBoundsSolveTheScoreEquation) {
  // (m - p)^2 = z^2 p (1 - p) / N at both bounds.
  for (std::size_t k : {1u, 7u, 15u, 22u, 29u}) {
    const double n = 30, m = k / n, z = 1.96;
    const auto w = wilsonInterval(k, 30, z);
    for (double p : {w.lower, w.upper}) EXPECT_NEAR((m - p) * (m - p), z * z * p * (1 - p) / n, 1e-14) << k;
    EXPECT_LT(w.lower, m);
    EXPECT_GT(w.upper, m);
  }
}

namespace {
double coverage(Interval (*f)(std::size_t, std::size_t, double), double p, std::size_t n) {
  double c = 0.0;
  for (std::size_t k = 0; k <= n; ++k) {
    const auto ci = f(k, n, kThesisZ95);
    if (ci.lower <= p && p <= ci.upper) {
      c += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                    k * std::log(p) + (n - k) * std::log1p(-p));
    }
  }
  return c;
}
}  // namespace

TEST(Intervals, WilsonCoversBetterNearOne) {
  // Exact binomial coverage at N = 30 (the pairwise sample size): the Wald interval
  // undercovers badly for a high correct rate, Wilson stays near 95%.
  EXPECT_LT(coverage(waldInterval, 0.97, 30), 0.65);
  EXPECT_GT(coverage(wilsonInterval, 0.97, 30), 0.93);
  EXPECT_LT(coverage(waldInterval, 0.95, 30), 0.80);
  EXPECT_GT(coverage(wilsonInterval, 0.95, 30), 0.93);
}

TEST(Intervals, EstimateAndEmptySample) {
  const auto e = estimateProportion(25, 30);
  EXPECT_EQ(e.n, 30u);
  EXPECT_EQ(e.correct, 25u);
  EXPECT_DOUBLE_EQ(e.mean_correct, 25.0 / 30);
  EXPECT_TRUE(std::isnan(estimateProportion(0, 0).mean_correct));
  EXPECT_TRUE(std::isnan(estimateProportion(0, 0).wilson_95.upper));
  EXPECT_TRUE(std::isnan(waldInterval(0, 0).lower));
  EXPECT_TRUE(std::isnan(wilsonInterval(0, 0).upper));
}

TEST(Intervals, OneWilsonZEverywhere) {
  // The constant is the exact quantile to the last bit, and every Wilson interval of a
  // proportion is the same one: the estimate's wilson_95, wilsonInterval's default and `ci
  // --method wilson` at 95 %, bit for bit, at every k of several n.
  EXPECT_EQ(kZ95, normalQuantile(0.975));
  EXPECT_EQ(kZ95, normalQuantile(1.0 - (1.0 - 0.95) / 2.0));
  for (std::size_t n : {1u, 7u, 30u, 36u, 150u}) {
    for (std::size_t k = 0; k <= n; ++k) {
      const auto ci = binomialInterval(k, n, 0.95, IntervalMethod::Wilson);
      const auto e = estimateProportion(k, n);
      EXPECT_EQ(e.wilson_95.lower, ci.lower) << k << "/" << n;
      EXPECT_EQ(e.wilson_95.upper, ci.upper) << k << "/" << n;
      EXPECT_EQ(wilsonInterval(k, n).lower, ci.lower) << k << "/" << n;
      EXPECT_EQ(wilsonInterval(k, n).upper, ci.upper) << k << "/" << n;
      // (4.7) keeps the thesis's z = 1.96.
      EXPECT_EQ(e.wald_95.lower, waldInterval(k, n, 1.96).lower);
    }
  }
  // The bounds solve the score equation (m - p)^2 = z^2 p (1 - p) / N at the exact z, and
  // move by ~4e-6 from those at 1.96 (the 6th digit the two used to differ in).
  const double m = 18.0 / 30;
  const auto w = estimateProportion(18, 30).wilson_95;
  for (double p : {w.lower, w.upper}) EXPECT_NEAR((m - p) * (m - p), kZ95 * kZ95 * p * (1 - p) / 30, 1e-15);
  EXPECT_GT(std::abs(w.upper - wilsonInterval(18, 30, 1.96).upper), 1e-6);
}

TEST(Intervals, SuccessesBeyondTrialsAreRefused) {
  using bioaware::test::expectInputError;
  expectInputError([] { waldInterval(5, 3); }, "successes", "5");
  expectInputError([] { wilsonInterval(5, 3); }, "successes", "5");
  expectInputError([] { estimateProportion(4, 3); }, "successes", "4");
}

// ---- every binomial interval of `psychophysics ci` (R's conventions) ----

namespace {
double binomialPmf(std::size_t k, std::size_t n, double p) {
  return std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                  (k ? k * std::log(p) : 0.0) + (n - k ? (n - k) * std::log1p(-p) : 0.0));
}
double upperTail(std::size_t k, std::size_t n, double p) {  // P(X >= k)
  double s = 0.0;
  for (std::size_t j = k; j <= n; ++j) s += binomialPmf(j, n, p);
  return s;
}
/// The regularized incomplete beta I_p(a, b) by Simpson's rule on the density in t = u^2,
/// which removes the u^(a-1) singularity for a = k + 1/2 (a second method beside Boost).
double betaCdfBySimpson(double p, double a, double b) {
  // t = u^2: the integrand 2 u^(2a-1) (1 - u^2)^(b-1) is smooth at 0 for a >= 1/2.
  const int steps = 20000;
  const double h = std::sqrt(p) / steps;
  double s = 0.0;
  for (int i = 0; i <= steps; ++i) {
    const double u = i * h, w = (i == 0 || i == steps) ? 1 : (i % 2 ? 4 : 2);
    s += w * 2 * std::pow(u, 2 * a - 1) * std::pow(1 - u * u, b - 1);
  }
  return s * h / 3 / std::exp(std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b));
}
}  // namespace

TEST(BinomialInterval, PublishedValuesOfR) {
  // R: prop.test(5, 10, correct = FALSE, conf.level = 0.9); binom.test(5, 10).
  auto w = binomialInterval(5, 10, 0.90, IntervalMethod::Wilson);
  EXPECT_NEAR(w.lower, 0.2692718, 5e-8);
  EXPECT_NEAR(w.upper, 0.7307282, 5e-8);
  auto cp = binomialInterval(5, 10, 0.95, IntervalMethod::ClopperPearson);
  EXPECT_NEAR(cp.lower, 0.187086, 5e-7);
  EXPECT_NEAR(cp.upper, 0.812914, 5e-7);
}

TEST(BinomialInterval, PublishedValuesOfTheCardsPackage) {
  // insightsengineering/cards tests/testthat/_snaps/proportion_ci.md (R 4, 7 digits).
  struct Case {
    std::size_t k, n;
    IntervalMethod m;
    double lo, hi;
  };
  const Case cases[] = {
      {5, 10, IntervalMethod::WaldCc, 0.1401025, 0.8598975},
      {32, 32, IntervalMethod::Wald, 1.0, 1.0},
      {0, 32, IntervalMethod::Wald, 0.0, 0.0},
      {32, 32, IntervalMethod::Wilson, 0.8928208, 1.0},
      {0, 32, IntervalMethod::Wilson, 0.0, 0.1071792},
      {5, 10, IntervalMethod::AgrestiCoull, 0.2365931, 0.7634069},
      {32, 32, IntervalMethod::AgrestiCoull, 0.8726819, 1.0},
      {0, 32, IntervalMethod::AgrestiCoull, 0.0, 0.1273181},
      {5, 10, IntervalMethod::Jeffreys, 0.2235287, 0.7764713},
      {32, 32, IntervalMethod::Jeffreys, 0.9250722, 1.0},
      {0, 32, IntervalMethod::Jeffreys, 0.0, 0.07492776},
  };
  for (const auto& c : cases) {
    const auto i = binomialInterval(c.k, c.n, 0.95, c.m);
    EXPECT_NEAR(i.lower, c.lo, 5e-8) << toString(c.m) << " " << c.k << "/" << c.n;
    EXPECT_NEAR(i.upper, c.hi, 5e-8) << toString(c.m) << " " << c.k << "/" << c.n;
  }
}

TEST(BinomialInterval, WilsonWithContinuityCorrectionMatchesNewcombe1998) {
  // Newcombe, Stat. Med. 17:857 (1998), table I, method 4 (score with continuity correction).
  struct Case {
    std::size_t k, n;
    double lo, hi;
  };
  for (const Case& c : {Case{81, 263, 0.2535, 0.3682}, Case{0, 20, 0.0, 0.2005}, Case{1, 29, 0.0018, 0.1963}}) {
    const auto i = binomialInterval(c.k, c.n, 0.95, IntervalMethod::WilsonCc);
    EXPECT_NEAR(i.lower, c.lo, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(i.upper, c.hi, 5e-5) << c.k << "/" << c.n;
  }
  // Newcombe's closed form of method 4 (his eqs. for L and U), away from k = n/2.
  const double z = 1.959963984540054;
  for (auto [k, n] : {std::pair<double, double>{15, 148}, {3, 10}, {7, 30}, {29, 30}}) {
    const double p = k / n;
    const double lo = (2 * n * p + z * z - 1 - z * std::sqrt(z * z - 2 - 1 / n + 4 * p * (n * (1 - p) + 1))) / (2 * (n + z * z));
    const double hi = (2 * n * p + z * z + 1 + z * std::sqrt(z * z + 2 - 1 / n + 4 * p * (n * (1 - p) - 1))) / (2 * (n + z * z));
    const auto i = binomialInterval(std::size_t(k), std::size_t(n), 0.95, IntervalMethod::WilsonCc);
    EXPECT_NEAR(i.lower, lo, 1e-12) << k << "/" << n;
    EXPECT_NEAR(i.upper, std::min(hi, 1.0), 1e-12) << k << "/" << n;
  }
  // R's prop.test limits Yates' 1/2 to |k - n/2|: at k = n/2 it equals the plain score interval.
  const auto a = binomialInterval(5, 10, 0.9, IntervalMethod::WilsonCc);
  const auto b = binomialInterval(5, 10, 0.9, IntervalMethod::Wilson);
  EXPECT_DOUBLE_EQ(a.lower, b.lower);
  EXPECT_DOUBLE_EQ(a.upper, b.upper);
}

TEST(BinomialInterval, ClopperPearsonBoundsAreTheBinomialTails) {
  // Exact: P(X >= k | p_lo) = alpha/2 and P(X <= k | p_hi) = alpha/2, summed term by term.
  for (std::size_t n : {7u, 30u, 120u}) {
    for (std::size_t k = 1; k < n; k += n / 5 + 1) {
      for (double level : {0.9, 0.95, 0.99}) {
        const auto i = binomialInterval(k, n, level, IntervalMethod::ClopperPearson);
        const double a2 = (1 - level) / 2;
        EXPECT_NEAR(upperTail(k, n, i.lower), a2, 1e-10) << k << "/" << n;
        EXPECT_NEAR(1.0 - upperTail(k + 1, n, i.upper), a2, 1e-10) << k << "/" << n;
      }
    }
  }
  EXPECT_EQ(binomialInterval(0, 12, 0.95, IntervalMethod::ClopperPearson).lower, 0.0);
  // 0/n: the upper bound solves (1 - p)^n = alpha/2.
  EXPECT_NEAR(binomialInterval(0, 12, 0.95, IntervalMethod::ClopperPearson).upper, 1 - std::pow(0.025, 1.0 / 12), 1e-12);
  EXPECT_EQ(binomialInterval(12, 12, 0.95, IntervalMethod::ClopperPearson).upper, 1.0);
}

TEST(BinomialInterval, JeffreysBoundsAreBetaQuantilesBySimpson) {
  for (auto [k, n] : {std::pair<std::size_t, std::size_t>{3, 17}, {9, 30}, {28, 30}}) {
    const auto i = binomialInterval(k, n, 0.95, IntervalMethod::Jeffreys);
    EXPECT_NEAR(betaCdfBySimpson(i.lower, k + 0.5, n - k + 0.5), 0.025, 2e-6) << k << "/" << n;
    EXPECT_NEAR(betaCdfBySimpson(i.upper, k + 0.5, n - k + 0.5), 0.975, 2e-6) << k << "/" << n;
  }
}

TEST(BinomialInterval, ClosedFormsOfTheNormalIntervals) {
  const double z = 1.959963984540054;  // Phi^-1(0.975)
  EXPECT_NEAR(normalQuantile(0.975), z, 1e-14);
  // 18/30: Wald with the exact z, Wilson equal to wilsonInterval at the same z.
  auto w = binomialInterval(18, 30, 0.95, IntervalMethod::Wald);
  EXPECT_NEAR(w.lower, 0.6 - z * std::sqrt(0.24 / 30), 1e-14);
  auto s = binomialInterval(18, 30, 0.95, IntervalMethod::Wilson);
  const auto ref = wilsonInterval(18, 30, z);
  EXPECT_NEAR(s.lower, ref.lower, 1e-14);
  EXPECT_NEAR(s.upper, ref.upper, 1e-14);
  // Agresti-Coull: Wald around (k + z^2/2) / (n + z^2).
  const double nt = 30 + z * z, pt = (18 + z * z / 2) / nt;
  auto ac = binomialInterval(18, 30, 0.95, IntervalMethod::AgrestiCoull);
  EXPECT_NEAR(ac.upper, pt + z * std::sqrt(pt * (1 - pt) / nt), 1e-14);
  // Every interval inside [0, 1] and around the estimate.
  for (int m = 0; m < 7; ++m) {
    for (std::size_t k = 0; k <= 10; ++k) {
      const auto i = binomialInterval(k, 10, 0.95, static_cast<IntervalMethod>(m));
      EXPECT_GE(i.lower, 0.0);
      EXPECT_LE(i.upper, 1.0);
      EXPECT_LE(i.lower, k / 10.0 + 1e-15);
      EXPECT_GE(i.upper, k / 10.0 - 1e-15);
    }
  }
}

TEST(BinomialInterval, BadInputNamesTheField) {
  using bioaware::test::expectInputError;
  expectInputError([] { binomialInterval(11, 10, 0.95, IntervalMethod::Wilson); }, "successes", "11");
  expectInputError([] { binomialInterval(0, 0, 0.95, IntervalMethod::Wilson); }, "trials", "0");
  expectInputError([] { binomialInterval(1, 10, 1.5, IntervalMethod::Wilson); }, "level", "1.5");
  expectInputError([] { parseIntervalMethod("exact", "--method"); }, "--method", "'exact'");
  expectInputError([] { binomialInterval(1, kMaxTrials + 1, 0.95, IntervalMethod::Wilson); }, "trials", "1000000000000001");
  for (const char* name : {"wald", "wald-cc", "wilson", "wilson-cc", "agresti-coull", "clopper-pearson", "jeffreys"})
    EXPECT_EQ(toString(parseIntervalMethod(name, "--method")), name);
}

TEST(BinomialInterval, TheLargestTrialCountWorksForEveryMethod) {
  // N = 10^15 (kMaxTrials): every method answers inside [0, 1] around K/N; the exact ones
  // (Clopper-Pearson, Jeffreys) agree with Wilson's to the normal approximation's accuracy.
  for (std::size_t k : {std::size_t{0}, std::size_t{5}, kMaxTrials / 3, kMaxTrials}) {
    const auto wilson = binomialInterval(k, kMaxTrials, 0.95, IntervalMethod::Wilson);
    for (int m = 0; m < 7; ++m) {
      const auto i = binomialInterval(k, kMaxTrials, 0.95, static_cast<IntervalMethod>(m));
      const double p = static_cast<double>(k) / static_cast<double>(kMaxTrials);
      EXPECT_TRUE(0.0 <= i.lower && i.lower <= p + 1e-15 && p - 1e-15 <= i.upper && i.upper <= 1.0)
          << toString(static_cast<IntervalMethod>(m)) << " " << k;
      if (k == kMaxTrials / 3) EXPECT_NEAR(i.upper - i.lower, wilson.upper - wilson.lower, 1e-9);
    }
  }
}
