// (2.6) and its solution (2.7): null space of A, closed-form elimination, under-constrained grasps.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "bioaware/grasp/quasistatic.hpp"
#include "grasp_fixtures.hpp"
#include "test_util.hpp"

namespace bioaware::grasp {
namespace {

using bioaware::test::expectInputError;
using bioaware::test::matricesNear;

Eigen::VectorXd stack(const Eigen::VectorXd& dw, const Eigen::VectorXd& dtau, const Eigen::VectorXd& df,
                      const Eigen::VectorXd& dq, const Eigen::VectorXd& du) {
  Eigen::VectorXd y(dw.size() + dtau.size() + df.size() + dq.size() + du.size());
  y << dw, dtau, df, dq, du;
  return y;
}

TEST(QuasiStatic, SolutionLiesInTheNullSpaceOfA) {
  std::mt19937 rng(11);
  for (bool preload : {false, true}) {
    GraspLinearization g = test::randomGrasp(4, 9, rng, preload);
    g.U = test::randomMatrix(9, 6, rng, 0.2);
    for (const QuasiStaticSolution& s : {solveQuasiStatic(g), solveQuasiStaticDense(g)}) {
    ASSERT_EQ(s.status, QuasiStaticStatus::Ok);
    const Eigen::MatrixXd A = quasiStaticMatrix(g);
    // Thesis: c_a − r_a columns of the null space; that is #w + #q (printed "#w − #q").
    EXPECT_EQ(A.cols() - A.rows(), 6 + 9);
    EXPECT_EQ(A.cols() - A.fullPivLu().rank(), 6 + 9);
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::VectorXd dw = test::randomMatrix(6, 1, rng), dq = test::randomMatrix(9, 1, rng, 0.01);
      const Eigen::VectorXd y = stack(dw, s.W_tau * dw + s.Q_tau * dq, s.W_f * dw + s.Q_f * dq, dq,
                                      s.W_u * dw + s.Q_u * dq);
      EXPECT_LT((A * y).norm(), 1e-9 * (1 + y.norm()));
    }
    }
  }
}

TEST(QuasiStatic, MatchesTheClosedFormElimination) {
  std::mt19937 rng(12);
  const GraspLinearization g = test::randomGrasp(3, 7, rng, true);
  const QuasiStaticSolution s = solveQuasiStatic(g);
  // (2.2) and (2.5): G Kc Gᵀ δu = δw + G Kc J δq.
  const Eigen::MatrixXd K = g.G * g.Kc * g.G.transpose();
  const Eigen::MatrixXd Qu = K.inverse() * g.G * g.Kc * g.J;
  const Eigen::MatrixXd Wu = K.inverse();
  const Eigen::MatrixXd Qf = g.Kc * (g.J - g.G.transpose() * Qu);
  const Eigen::MatrixXd Wf = -g.Kc * g.G.transpose() * Wu;
  const Eigen::MatrixXd Qtau = g.Omega + g.J.transpose() * Qf;
  EXPECT_TRUE(matricesNear(s.Q_u, Qu, 1e-9));
  EXPECT_TRUE(matricesNear(s.W_u, Wu, 1e-9));
  EXPECT_TRUE(matricesNear(s.Q_f, Qf, 1e-7));
  EXPECT_TRUE(matricesNear(s.W_f, Wf, 1e-9));
  EXPECT_TRUE(matricesNear(s.Q_tau, Qtau, 1e-8));
  // Without δw the contact forces are internal: G δf = 0.
  EXPECT_LT((g.G * s.Q_f).norm(), 1e-8);
}

TEST(QuasiStatic, BlockEliminationAgreesWithTheDenseSolve) {
  std::mt19937 rng(13);
  GraspLinearization g = test::randomGrasp(5, 20, rng, true);
  g.U = test::randomMatrix(20, 6, rng, 0.2);
  const QuasiStaticSolution a = solveQuasiStatic(g), b = solveQuasiStaticDense(g);
  EXPECT_EQ(a.rank, b.rank);
  EXPECT_TRUE(matricesNear(a.Q_tau, b.Q_tau, 1e-8 * b.Q_tau.norm()));
  EXPECT_TRUE(matricesNear(a.W_tau, b.W_tau, 1e-8 * b.W_tau.norm()));
  EXPECT_TRUE(matricesNear(a.Q_f, b.Q_f, 1e-8 * b.Q_f.norm()));
  EXPECT_TRUE(matricesNear(a.Q_u, b.Q_u, 1e-8 * b.Q_u.norm()));
  EXPECT_TRUE(matricesNear(a.W_u, b.W_u, 1e-8 * b.W_u.norm()));
}

TEST(QuasiStatic, TwoFingerSphereLeavesTheSpinFree) {
  GraspLinearization g;
  const auto contacts = test::sphereContacts(0.03);
  g.G = graspMatrix(contacts, Eigen::Vector3d::Zero());
  g.J = Eigen::MatrixXd::Identity(6, 6);  // two Cartesian fingers
  g.Kc = 1000.0 * Eigen::MatrixXd::Identity(6, 6);
  const QuasiStaticSolution s = solveQuasiStatic(g);
  EXPECT_EQ(s.status, QuasiStaticStatus::ObjectUnderconstrained);
  EXPECT_EQ(solveQuasiStaticDense(g).status, QuasiStaticStatus::ObjectUnderconstrained);
  ASSERT_EQ(s.free_object_motions.cols(), 1);
  Eigen::VectorXd spin = Eigen::VectorXd::Zero(6);
  spin(3) = 1;  // rotation about x, the line of the contacts
  EXPECT_NEAR(std::abs(s.free_object_motions.col(0).dot(spin)), 1.0, 1e-12);
  // By hand: both fingers move +x by d: the object follows, no force.
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(6);
  dq(0) = dq(3) = 1e-3;
  EXPECT_LT((s.Q_f * dq).norm(), 1e-9);
  EXPECT_NEAR((s.Q_u * dq)(0), 1e-3, 1e-12);
  // Squeeze: the first finger +x, the second −x: forces k·d along the normals.
  dq.setZero();
  dq(0) = 1e-3;
  dq(3) = -1e-3;
  Eigen::VectorXd df(6);
  df << 1, 0, 0, -1, 0, 0;
  EXPECT_TRUE(matricesNear(s.Q_f * dq, df, 1e-9));
  EXPECT_LT((s.Q_u * dq).norm(), 1e-12);
}

TEST(QuasiStatic, BadSizesNameTheMatrix) {
  GraspLinearization g;
  g.G = Eigen::MatrixXd::Zero(6, 3);
  g.J = Eigen::MatrixXd::Zero(4, 2);
  g.Kc = Eigen::MatrixXd::Identity(3, 3);
  expectInputError([&] { solveQuasiStatic(g); }, "J", "expected 3x2");
  g.J = Eigen::MatrixXd::Zero(3, 2);
  g.Omega = Eigen::MatrixXd::Zero(3, 3);
  expectInputError([&] { solveQuasiStatic(g); }, "Omega", "expected 2x2");
  g.Omega.resize(0, 0);
  g.Kc(0, 0) = std::nan("");
  expectInputError([&] { solveQuasiStatic(g); }, "Kc", "finite");
}

}  // namespace
}  // namespace bioaware::grasp
