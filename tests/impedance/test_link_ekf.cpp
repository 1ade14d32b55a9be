// The link EKF recovers I and N of a linear system and keeps P symmetric positive definite.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "bioaware/impedance/link_ekf.hpp"
#include "test_util.hpp"

using namespace bioaware::impedance;

TEST(LinkEkf, TransitionIsTheCorrectedDiscreteModel) {
  const Eigen::Vector4d x(0.1, 2.0, 20.0, 6.0);  // I = 0.05, N = 0.3
  const double u = 1.5, T = 1e-3;
  const Eigen::Vector4d n = LinkEkf::transition(x, u, T);
  // I q'' + N q' = u  ->  q'' = u / I - (N / I) q' = x3 u - x4 x2
  const double a = 20.0 * 1.5 - 6.0 * 2.0;
  EXPECT_DOUBLE_EQ(n[0], 0.1 + T * 2.0 + 0.5 * T * T * a);
  EXPECT_DOUBLE_EQ(n[1], 2.0 + T * a);
  EXPECT_DOUBLE_EQ(n[2], 20.0);
  EXPECT_DOUBLE_EQ(n[3], 6.0);
  // Jacobian against central finite differences, column by column.
  const Eigen::Matrix4d F = LinkEkf::transitionJacobian(x, u, T);
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector4d e = Eigen::Vector4d::Zero();
    e[j] = 1e-6;
    const Eigen::Vector4d col = (LinkEkf::transition(x + e, u, T) - LinkEkf::transition(x - e, u, T)) / 2e-6;
    EXPECT_TRUE(bioaware::test::matricesNear(F.col(j), col, 1e-8)) << "column " << j;
  }
}

TEST(LinkEkf, RecoversInertiaAndDampingOfALinearSystem) {
  const double I = 0.05, N = 0.3, T = 1e-3, h = 1e-5;
  LinkEkfConfig c;
  c.Q = Eigen::Vector4d(1e-10, 1e-6, 1e-6, 1e-6).asDiagonal();
  c.R = Eigen::Vector2d(1e-8, 1e-4).asDiagonal();
  c.P0 = Eigen::Vector4d(1.0, 1.0, 1e4, 1e4).asDiagonal();
  LinkEkf ekf(c, T);
  double q = 0.0, dq = 0.0;
  const auto u = [](double t) { return 2.0 * std::sin(2 * M_PI * 1.3 * t) + std::sin(2 * M_PI * 3.1 * t); };
  for (int k = 0; k < 10000; ++k) {
    const double t = k * T;
    ASSERT_NE(ekf.step(u(t), q, dq), EkfStatus::NonFiniteInput);
    for (int j = 0; j < 100; ++j) {  // u varies continuously within the sample
      const double a = (u(t + j * h) - N * dq) / I;
      q += h * dq + 0.5 * h * h * a;
      dq += h * a;
    }
    const Eigen::Matrix4d& P = ekf.covariance();
    ASSERT_TRUE(bioaware::test::matricesNear(P, P.transpose(), 0.0));
    ASSERT_EQ(Eigen::LLT<Eigen::Matrix4d>(P).info(), Eigen::Success) << "P not SPD at k = " << k;
  }
  EXPECT_NEAR(ekf.inertia(), I, 0.01 * I);
  EXPECT_NEAR(ekf.damping(), N, 0.02 * N);
}

TEST(LinkEkf, NonFiniteInputLeavesStateUnchanged) {
  LinkEkf ekf(LinkEkfConfig{}, 1e-3);
  ekf.step(1.0, 0.01, 0.1);
  const Eigen::Vector4d x = ekf.state();
  const Eigen::Matrix4d P = ekf.covariance();
  EXPECT_EQ(ekf.step(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0), EkfStatus::NonFiniteInput);
  EXPECT_EQ(ekf.step(1.0, std::numeric_limits<double>::infinity(), 0.0), EkfStatus::NonFiniteInput);
  EXPECT_EQ(ekf.state(), x);
  EXPECT_EQ(ekf.covariance(), P);
  EXPECT_TRUE(std::isnan(LinkEkf(LinkEkfConfig{}, 1e-3).inertia()));  // x3 = 0: no estimate yet
}
