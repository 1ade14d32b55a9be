// The stiffness observer (3.16)/(3.28) and its RLS variant converge on a linear spring.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bioaware/impedance/stiffness_observer.hpp"
#include "bioaware/core/error.hpp"

using namespace bioaware::impedance;

namespace {

/// Sigma = K(t) delta with delta = 0.1 sin(2 pi t) + 0.05 sin(2 pi 3.3 t): exact rates.
double runObserver(StiffnessObserver& obs, double (*K)(double), double duration) {
  const double T = 1e-3;
  for (int k = 0; k * T < duration; ++k) {
    const double t = k * T;
    const double dd = 0.1 * 2 * M_PI * std::cos(2 * M_PI * t) + 0.05 * 2 * M_PI * 3.3 * std::cos(2 * M_PI * 3.3 * t);
    obs.step(K(t) * dd, dd, 0.0, 0.0, T);  // K constant between its steps: Sigma' = K delta'
  }
  return obs.stiffness();
}

double constantK(double) { return 80.0; }
double stepK(double t) { return t < 3.0 ? 40.0 : 110.0; }

}  // namespace

TEST(StiffnessObserver, ContinuousLawDrivesTheErrorDown) {
  // (3.16)-(3.19): with no stiffness change, V' = -alpha e^2 |delta'| < 0.
  const double K = 50.0, K_hat = 20.0, dd = 0.3;
  const double rate = stiffnessObserverRate(10.0, K_hat, K * dd, dd);
  EXPECT_GT(rate * (K - K_hat), 0.0);
  EXPECT_DOUBLE_EQ(stiffnessObserverRate(10.0, K_hat, K * -dd, -dd), rate);  // sgn makes it sign-independent
  EXPECT_DOUBLE_EQ(stiffnessObserverRate(10.0, K_hat, 1.0, 0.0), 0.0);       // sgn(0) = 0 (3.17)
}

TEST(StiffnessObserver, ContinuousLawConvergesOnALinearSpring) {
  // Integrate (3.16) finely (RK4 in time) with the exact Sigma' = K delta': the error decays as
  // exp(-alpha int |delta'| dt), (3.19) with u' = 0.
  const double K = 75.0, alpha = 20.0, h = 1e-5;
  double K_hat = 0.0;
  const auto dd = [](double t) { return 0.5 * std::cos(2 * M_PI * t) + 0.3 * std::cos(2 * M_PI * 2.3 * t); };
  const auto f = [&](double t, double k) { return stiffnessObserverRate(alpha, k, K * dd(t), dd(t)); };
  for (int i = 0; i < 200000; ++i) {
    const double t = i * h;
    const double k1 = f(t, K_hat), k2 = f(t + h / 2, K_hat + h / 2 * k1), k3 = f(t + h / 2, K_hat + h / 2 * k2),
                 k4 = f(t + h, K_hat + h * k3);
    K_hat += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_NEAR(K_hat, K, 1e-3 * K);
}

TEST(StiffnessObserver, GradientLawConvergesOnConstantThenStepStiffness) {
  StiffnessObserver a({StiffnessLaw::Gradient, 200.0, 0.0});
  EXPECT_NEAR(runObserver(a, constantK, 3.0), 80.0, 0.01 * 80.0);
  StiffnessObserver b({StiffnessLaw::Gradient, 200.0, 0.0});
  EXPECT_NEAR(runObserver(b, stepK, 6.0), 110.0, 0.01 * 110.0);
}

TEST(StiffnessObserver, RlsConvergesOnConstantThenStepStiffness) {
  StiffnessObserverConfig c;
  c.law = StiffnessLaw::RecursiveLeastSquares;
  c.forgetting = 0.99;
  StiffnessObserver a(c);
  EXPECT_NEAR(runObserver(a, constantK, 1.0), 80.0, 1e-6 * 80.0);
  StiffnessObserver b(c);
  EXPECT_NEAR(runObserver(b, stepK, 4.0), 110.0, 1e-4 * 110.0);
}

TEST(StiffnessObserver, NonFiniteInputIsRejected) {
  StiffnessObserver a({StiffnessLaw::Gradient, 200.0, 5.0});
  EXPECT_FALSE(a.step(std::numeric_limits<double>::quiet_NaN(), 1.0, 0.0, 0.0, 1e-3));
  EXPECT_FALSE(a.step(1.0, std::numeric_limits<double>::infinity(), 0.0, 0.0, 1e-3));
  EXPECT_DOUBLE_EQ(a.stiffness(), 5.0);
}

TEST(StiffnessObserver, PolynomialTermsFollowANonlinearSpring) {
  // Sigma = k1 d + k3 d^3: stiffness k1 + 3 k3 d^2 changes within every period of the motion.
  StiffnessObserverConfig c;
  c.law = StiffnessLaw::RecursiveLeastSquares;
  c.forgetting = 0.99;
  c.terms = {RegressorTerm::D1Rate, RegressorTerm::D1TimesD1Rate, RegressorTerm::D1SquaredD1Rate};
  StiffnessObserver obs(c);
  const double k1 = 20.0, k3 = 300.0, T = 1e-3;
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const double t = i * T, w = 2 * M_PI * 1.3;
    const double d = 0.3 * std::sin(w * t), dd = 0.3 * w * std::cos(w * t);
    obs.step((k1 + 3 * k3 * d * d) * dd, JointKinematics{d, dd, 0.0, 0.0, 0.0, 0.0}, T);
    if (t > 1.0) worst = std::max(worst, std::abs(obs.stiffness() - (k1 + 3 * k3 * d * d)));
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_THROW(regressorTermFromName("nonsense"), bioaware::InputError);
}
