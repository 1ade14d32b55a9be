// Internal forces, rigid-body motions, grasp stiffness (vs Woodbury form and a direct solve),
// manipulability and G's quality indices.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <random>

#include "bioaware/grasp/analysis.hpp"
#include "bioaware/grasp/synergies.hpp"
#include "grasp_fixtures.hpp"
#include "test_util.hpp"

namespace bioaware::grasp {
namespace {

using bioaware::test::matricesNear;

TEST(Analysis, StiffnessEqualsTheSeriesSpringFormWithoutPreload) {
  std::mt19937 rng(41);
  const GraspLinearization g = test::randomGrasp(4, 10, rng);
  const Eigen::MatrixXd Kq = test::randomSpd(10, 0.5, 2.0, rng);
  const Eigen::MatrixXd K = graspStiffness(g, Kq, Eigen::MatrixXd::Identity(10, 10));
  const Eigen::MatrixXd series =
      g.G * (g.Kc.inverse() + g.J * Kq.inverse() * g.J.transpose()).inverse() * g.G.transpose();
  EXPECT_TRUE(matricesNear(K, series, 1e-8 * series.norm()));
  EXPECT_TRUE(matricesNear(K, K.transpose(), 1e-8 * K.norm()));
}

TEST(Analysis, AdaptiveStiffnessMatchesTheDirectSolve) {
  std::mt19937 rng(42);
  const GraspLinearization g = test::randomGrasp(3, 7, rng, true);
  const Eigen::MatrixXd Ka = test::randomSpd(7, 0.5, 2.0, rng);
  const Eigen::MatrixXd R = test::randomMatrix(2, 7, rng);
  const Eigen::MatrixXd K = graspStiffness(g, Ka, nullBasis(R));
  // Unknowns (δw, δτ, δf, δq, δη) for a given δu: (2.6), (2.21), R δq = 0.
  const Eigen::Index nq = 7, c = 9;
  const Eigen::MatrixXd A = quasiStaticMatrix(g);
  const Eigen::Index n = 6 + nq + c + nq + 2;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  M.topLeftCorner(A.rows(), 6 + nq + c + nq) = A.leftCols(6 + nq + c + nq);
  const Eigen::MatrixXd Au = A.rightCols(6);
  M.block(A.rows(), 6, nq, nq).setIdentity();  // δτ + Ka δq − Rᵀ δη = 0
  M.block(A.rows(), 6 + nq + c, nq, nq) = Ka;
  M.block(A.rows(), 6 + nq + c + nq, nq, 2) = -R.transpose();
  M.block(A.rows() + nq, 6 + nq + c, 2, nq) = R;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 6);
  rhs.topRows(A.rows()) = -Au;
  const Eigen::MatrixXd sol = M.fullPivLu().solve(rhs);
  EXPECT_TRUE(matricesNear(K, sol.topRows(6), 1e-8 * K.norm()));
}

TEST(Analysis, InternalForcesAndRigidMotionsOfTheTwoFingerSphere) {
  const auto contacts = test::sphereContacts(0.03);
  GraspLinearization g;
  g.G = graspMatrix(contacts, Eigen::Vector3d::Zero());
  g.J = Eigen::MatrixXd::Identity(6, 6);
  g.Kc = 800.0 * Eigen::MatrixXd::Identity(6, 6);
  const Eigen::MatrixXd E = internalForcesBasis(g.G);
  ASSERT_EQ(E.cols(), 1);  // the squeeze
  Eigen::VectorXd squeeze(6);
  squeeze << 1, 0, 0, -1, 0, 0;
  EXPECT_NEAR(std::abs(E.col(0).dot(squeeze.normalized())), 1.0, 1e-12);
  const QuasiStaticSolution s = solveQuasiStatic(g);
  EXPECT_EQ(controllableInternalForces(s, Eigen::MatrixXd::Identity(6, 6)).cols(), 1);
  // A synergy moving both fingers the same way controls no internal force.
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(6, 1);
  S(0, 0) = S(3, 0) = 1;
  EXPECT_EQ(controllableInternalForces(s, S).cols(), 0);
  // Rigid-body motions: every object motion, the fingers following (J = I): 6; plus the spin about x
  // with the fingers still. With the synergy S: translation along x only.
  EXPECT_EQ(rigidBodyMotions(g.G, g.J, Eigen::MatrixXd::Identity(6, 6)).cols(), 6);
  const Eigen::MatrixXd rb = rigidBodyMotions(g.G, g.J, S);
  ASSERT_EQ(rb.cols(), 2);  // (δσ, δu) = (1, e_x) and (0, spin about x)
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT((g.J * S * rb.block(0, k, 1, 1) - g.G.transpose() * rb.block(1, k, 6, 1)).norm(), 1e-12);
  }
}

TEST(Analysis, ManipulabilityAndQualityIndices) {
  std::mt19937 rng(43);
  const GraspLinearization g = test::randomGrasp(3, 9, rng);
  const QuasiStaticSolution s = solveQuasiStatic(g);
  const Eigen::MatrixXd S = test::randomMatrix(9, 2, rng);
  const Ellipsoid e = manipulabilityEllipsoid(s, S);
  ASSERT_EQ(e.semi_axes.size(), 2);
  // The image of the right singular vectors: M v = σ u; check via ‖M x‖ ≤ σ_max for unit x.
  const Eigen::MatrixXd M = s.Q_u * S;
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd x = test::randomMatrix(2, 1, rng).normalized();
    EXPECT_LE((M * x).norm(), e.semi_axes(0) * (1 + 1e-12));
    EXPECT_GE((M * x).norm(), e.semi_axes(1) * (1 - 1e-12));
  }
  const GraspMatrixQuality q = graspMatrixQuality(g.G);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(g.G * g.G.transpose());
  EXPECT_NEAR(q.min_singular_value, std::sqrt(eig.eigenvalues()(0)), 1e-12);
  EXPECT_NEAR(q.isotropy, std::sqrt(eig.eigenvalues()(0) / eig.eigenvalues()(5)), 1e-12);
  EXPECT_EQ(graspMatrixQuality(graspMatrix(test::sphereContacts(0.03), Eigen::Vector3d::Zero())).min_singular_value >
                1e-12,
            false);
}

}  // namespace
}  // namespace bioaware::grasp
