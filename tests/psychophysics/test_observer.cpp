// The Weber observer: closed forms against Monte Carlo, quadrature rows, and the fit.
#include "bioaware/psychophysics/observer.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

#include <cmath>

using namespace bioaware::psychophysics;

TEST(Observer, PairwiseProbabilityClosedFormAndLimits) {
  WeberObserver o;
  o.weber_fraction = 0.1;
  // SS1 vs SS3: |ln(67/118)| / (sqrt 2 * 0.1) = 4.0026 -> Phi = 0.99997
  EXPECT_NEAR(pairwiseCorrectProbability(o, 0, 2), 0.5 * std::erfc(-std::log(118.0 / 67) / 0.2), 1e-15);
  EXPECT_GT(pairwiseCorrectProbability(o, 0, 2), pairwiseCorrectProbability(o, 1, 2));
  EXPECT_GT(pairwiseCorrectProbability(o, 1, 2), pairwiseCorrectProbability(o, 3, 2));  // SS4 is closest
  o.weber_fraction = 1e-6;
  EXPECT_NEAR(pairwiseCorrectProbability(o, 3, 2), 1.0, 1e-12);
  o.weber_fraction = 1e6;
  EXPECT_NEAR(pairwiseCorrectProbability(o, 3, 2), 0.5, 1e-6);
}

TEST(Observer, SimulatedPairwiseConvergesToTheClosedForm) {
  WeberObserver o;
  o.weber_fraction = 0.08;
  std::mt19937_64 rng(7);
  for (int c : {0, 1, 3, 4}) {
    const int n = 40000;
    int correct = 0;
    for (int k = 0; k < n; ++k) correct += simulatePairwise(o, c, kStandard, rng);
    const double p = pairwiseCorrectProbability(o, c, kStandard);
    EXPECT_NEAR(correct / double(n), p, 4.5 * std::sqrt(p * (1 - p) / n) + 1e-4) << specimenLabel(c);
  }
}

TEST(Observer, ExpectedConfusionIsStochasticAndMatchesSimulation) {
  WeberObserver o;
  o.weber_fraction = 0.12;
  const auto P = expectedRankingConfusion(o);
  for (int i = 0; i < kSpecimenCount; ++i) {
    EXPECT_NEAR(P.row(i).sum(), 1.0, 1e-9);
    EXPECT_NEAR(P.col(i).sum(), 1.0, 1e-9);  // every ranking uses every rank once
  }
  std::mt19937_64 rng(11);
  const int n = 40000;
  Eigen::Matrix<double, 5, 5> counts = Eigen::Matrix<double, 5, 5>::Zero();
  for (int k = 0; k < n; ++k) {
    const auto r = simulateRanking(o, rng);
    ASSERT_TRUE(isPermutation(r));
    for (int i = 0; i < kSpecimenCount; ++i) counts(i, r[i]) += 1;
  }
  counts /= n;
  EXPECT_LT((counts - P).cwiseAbs().maxCoeff(), 0.012);
  // Two specimens far apart from the others: the analytic pairwise case. With w tiny the
  // ranking is always right.
  o.weber_fraction = 1e-4;
  EXPECT_NEAR(expectedRankingAccuracy(o), 1.0, 1e-9);
}

TEST(Observer, FitRecoversTheWeberFraction) {
  WeberObserver o;
  for (double w : {0.05, 0.15, 0.4}) {
    o.weber_fraction = w;
    const double acc = expectedRankingAccuracy(o);
    EXPECT_NEAR(fitWeberFraction(o.stiffness_N_per_m, acc), w, 1e-6 * w) << w;
  }
  // Monotone: noisier observers rank worse.
  o.weber_fraction = 0.1;
  const double a1 = expectedRankingAccuracy(o);
  o.weber_fraction = 0.2;
  EXPECT_LT(expectedRankingAccuracy(o), a1);
  bioaware::test::expectInputError([&] { fitWeberFraction(o.stiffness_N_per_m, 1.0); }, "total_accuracy", "1");
  bioaware::test::expectInputError([&] { fitWeberFraction(o.stiffness_N_per_m, 0.2); }, "total_accuracy", "0.2");
  auto k = o.stiffness_N_per_m;
  k[3] = -5;
  bioaware::test::expectInputError([&] { fitWeberFraction(k, 0.5); }, "stiffness_N_per_m[3]", "-5");
}
