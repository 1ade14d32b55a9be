// Wald (4.7) and Wilson intervals against closed forms, published values and exact coverage.
#include "bioaware/psychophysics/intervals.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace bioaware::psychophysics;

TEST(Intervals, WaldIsTheThesisFormula) {
  // 18 of 30: m = 0.6, half-width 1.96 sqrt(0.24 / 30) = 0.175307...
  const auto w = waldInterval(18, 30);
  const double half = 1.96 * std::sqrt(0.6 * 0.4 / 30.0);
  EXPECT_NEAR(half, 0.1753077294359835, 1e-15);
  EXPECT_NEAR(w.lo, 0.6 - half, 1e-15);
  EXPECT_NEAR(w.hi, 0.6 + half, 1e-15);
}

TEST(Intervals, WaldDegeneratesAndIsClippedAtTheEnds) {
  auto w = waldInterval(0, 30);
  EXPECT_EQ(w.lo, 0.0);
  EXPECT_EQ(w.hi, 0.0);  // the known defect the Wilson interval repairs
  w = waldInterval(30, 30);
  EXPECT_EQ(w.lo, 1.0);
  EXPECT_EQ(w.hi, 1.0);
  w = waldInterval(29, 30);  // 0.9667 + 0.0642 > 1: clipped
  EXPECT_EQ(w.hi, 1.0);
  EXPECT_NEAR(w.lo, 29.0 / 30 - 1.96 * std::sqrt(29.0 / 30 * (1.0 / 30) / 30), 1e-15);
}

TEST(Intervals, WilsonAtZeroAndAllSuccesses) {
  const double z2 = 1.96 * 1.96;
  for (std::size_t n : {1u, 5u, 30u, 36u, 1000u}) {
    const auto a = wilsonInterval(0, n);
    EXPECT_EQ(a.lo, 0.0);
    EXPECT_NEAR(a.hi, z2 / (n + z2), 1e-14) << n;
    const auto b = wilsonInterval(n, n);
    EXPECT_NEAR(b.lo, n / (n + z2), 1e-14) << n;
    EXPECT_EQ(b.hi, 1.0);
  }
}

TEST(Intervals, WilsonMatchesNewcombe1998) {
  // Newcombe, Stat. Med. 17:857 (1998), table I, method 3 (score, no continuity correction).
  auto w = wilsonInterval(81, 263);
  EXPECT_NEAR(w.lo, 0.2553, 5e-5);
  EXPECT_NEAR(w.hi, 0.3662, 5e-5);
  w = wilsonInterval(15, 148);
  EXPECT_NEAR(w.lo, 0.0624, 5e-5);
  EXPECT_NEAR(w.hi, 0.1605, 5e-5);
  w = wilsonInterval(0, 20);
  EXPECT_NEAR(w.hi, 0.1611, 5e-5);
}

TEST(Intervals, WilsonBoundsSolveTheScoreEquation) {
  // (m - p)^2 = z^2 p (1 - p) / N at both bounds.
  for (std::size_t k : {1u, 7u, 15u, 22u, 29u}) {
    const double n = 30, m = k / n, z = 1.96;
    const auto w = wilsonInterval(k, 30, z);
    for (double p : {w.lo, w.hi}) EXPECT_NEAR((m - p) * (m - p), z * z * p * (1 - p) / n, 1e-14) << k;
    EXPECT_LT(w.lo, m);
    EXPECT_GT(w.hi, m);
  }
}

namespace {
double coverage(Interval (*f)(std::size_t, std::size_t, double), double p, std::size_t n) {
  double c = 0.0;
  for (std::size_t k = 0; k <= n; ++k) {
    const auto ci = f(k, n, kThesisZ95);
    if (ci.lo <= p && p <= ci.hi) {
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
  EXPECT_DOUBLE_EQ(e.mean, 25.0 / 30);
  EXPECT_TRUE(std::isnan(estimateProportion(0, 0).mean));
  EXPECT_TRUE(std::isnan(waldInterval(0, 0).lo));
  EXPECT_TRUE(std::isnan(wilsonInterval(0, 0).hi));
}
