// (2.14), (2.18), (2.22), (2.24) against direct solves of (2.6) with the synergy equations appended.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "bioaware/grasp/synergies.hpp"
#include "grasp_fixtures.hpp"
#include "test_util.hpp"

namespace bioaware::grasp {
namespace {

using bioaware::test::expectInputError;
using bioaware::test::matricesNear;

/// The unknowns (δτ, δf, δq, δu, extra) of (2.6) with δw = 0, plus `rows` synergy equations
/// written as E · [δτ; δf; δq; δu; extra] = rhs. Returns δq from one full-pivot LU solve.
struct DirectSystem {
  Eigen::Index nq, c, extra;
  Eigen::MatrixXd M;
  Eigen::VectorXd rhs;
  DirectSystem(const GraspLinearization& g, Eigen::Index extra_unknowns, Eigen::Index synergy_rows)
      : nq(g.J.cols()), c(g.G.cols()), extra(extra_unknowns) {
    const Eigen::MatrixXd A = quasiStaticMatrix(g);
    const Eigen::Index n = nq + c + nq + 6 + extra;
    M = Eigen::MatrixXd::Zero(A.rows() + synergy_rows, n);
    M.topLeftCorner(A.rows(), nq + c + nq + 6) = A.rightCols(nq + c + nq + 6);  // δw = 0 dropped
    rhs = Eigen::VectorXd::Zero(M.rows());
  }
  Eigen::Index tau() const { return 0; }
  Eigen::Index q() const { return nq + c; }
  Eigen::Index x() const { return nq + c + nq + 6; }
  Eigen::Index row0() const { return 6 + nq + c; }
  Eigen::VectorXd dq() const {
    EXPECT_EQ(M.rows(), M.cols());
    Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
    EXPECT_TRUE(lu.isInvertible());
    return lu.solve(rhs).segment(q(), nq);
  }
};

class Synergies : public ::testing::Test {
 protected:
  std::mt19937 rng{21};
  GraspLinearization g = test::randomGrasp(3, 8, rng, true);
  QuasiStaticSolution s = solveQuasiStatic(g);
  Eigen::MatrixXd K = test::randomSpd(8, 0.5, 3.0, rng);  // N·m/rad
  Eigen::MatrixXd S = test::randomMatrix(8, 2, rng);
};

TEST_F(Synergies, SoftPositionMatchesTheDirectSolve) {
  const SynergyMap m = softPositionMap(s.Q_tau, K, S);
  ASSERT_TRUE(m.ok()) << m.reason;
  const Eigen::VectorXd dsigma = test::randomMatrix(2, 1, rng, 0.05);
  // δτ + Ks δq = Ks S δσ  (2.10)–(2.11)
  DirectSystem d(g, 0, 8);
  d.M.block(d.row0(), d.tau(), 8, 8).setIdentity();
  d.M.block(d.row0(), d.q(), 8, 8) = K;
  d.rhs.tail(8) = K * S * dsigma;
  EXPECT_TRUE(matricesNear(m.dq_per_input * dsigma, d.dq(), 1e-10));
  // (2.16) against (2.12) with (2.11).
  const Eigen::VectorXd dq = m.dq_per_input * dsigma;
  EXPECT_TRUE(matricesNear(m.force_per_position * dsigma, S.transpose() * K * (S * dsigma - dq), 1e-10));
  // (2.13): δτ = Qτ δq equals Ks (δq_r − δq).
  EXPECT_TRUE(matricesNear(s.Q_tau * dq, K * (S * dsigma - dq), 1e-10));
}

TEST_F(Synergies, SoftForceMatchesTheDirectSolve) {
  const SynergyMap m = softForceMap(s.Q_tau, K, S);
  ASSERT_TRUE(m.ok()) << m.reason;
  const Eigen::VectorXd deps = test::randomMatrix(2, 1, rng, 0.05);
  // unknown δσ; rows: δτ + Ks δq − Ks S δσ = 0; Sᵀ δτ = δε  (2.12)
  DirectSystem d(g, 2, 10);
  d.M.block(d.row0(), d.tau(), 8, 8).setIdentity();
  d.M.block(d.row0(), d.q(), 8, 8) = K;
  d.M.block(d.row0(), d.x(), 8, 2) = -K * S;
  d.M.block(d.row0() + 8, d.tau(), 2, 8) = S.transpose();
  d.rhs.tail(2) = deps;
  EXPECT_TRUE(matricesNear(m.dq_per_input * deps, d.dq(), 1e-9));
}

TEST_F(Synergies, AdaptiveForceAndPositionMatchTheDirectSolve) {
  const Eigen::MatrixXd R = test::randomMatrix(2, 8, rng);
  const SynergyMap mf = adaptiveForceMap(s.Q_tau, K, R);
  const SynergyMap mp = adaptivePositionMap(s.Q_tau, K, R);
  ASSERT_TRUE(mf.ok() && mp.ok());
  const Eigen::VectorXd deta = test::randomMatrix(2, 1, rng, 0.05);
  {  // (2.21): δτ + Ka δq = Rᵀ δη
    DirectSystem d(g, 0, 8);
    d.M.block(d.row0(), d.tau(), 8, 8).setIdentity();
    d.M.block(d.row0(), d.q(), 8, 8) = K;
    d.rhs.tail(8) = R.transpose() * deta;
    EXPECT_TRUE(matricesNear(mf.dq_per_input * deta, d.dq(), 1e-9));
  }
  const Eigen::VectorXd dz = test::randomMatrix(2, 1, rng, 0.01);
  {  // unknown δη; rows (2.21) and (2.19): R δq = δz
    DirectSystem d(g, 2, 10);
    d.M.block(d.row0(), d.tau(), 8, 8).setIdentity();
    d.M.block(d.row0(), d.q(), 8, 8) = K;
    d.M.block(d.row0(), d.x(), 8, 2) = -R.transpose();
    d.M.block(d.row0() + 8, d.q(), 2, 8) = R;
    d.rhs.tail(2) = dz;
    const Eigen::VectorXd dq = d.dq();
    EXPECT_TRUE(matricesNear(mp.dq_per_input * dz, dq, 1e-9));
    EXPECT_TRUE(matricesNear(R * dq, dz, 1e-12));
  }
}

TEST_F(Synergies, ResponseFollowsTwoPointSevenAndStatusesNameTheMatrix) {
  const Eigen::VectorXd dq = test::randomMatrix(8, 1, rng, 0.01), dw = test::randomMatrix(6, 1, rng);
  const GraspResponse r = graspResponse(s, dq, dw);
  EXPECT_TRUE(matricesNear(r.df, s.Q_f * dq + s.W_f * dw, 0));
  // No contact stiffness (Qτ = 0): force-controlled soft synergies are undetermined.
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(8, 8);
  const SynergyMap bad = softForceMap(zero, K, S);
  EXPECT_EQ(bad.status, SynergyStatus::Singular);
  EXPECT_NE(bad.reason.find("(2.17)"), std::string::npos) << bad.reason;
  // Ks + Qτ singular.
  const SynergyMap bad2 = softPositionMap(zero, zero, S);
  EXPECT_EQ(bad2.status, SynergyStatus::Singular);
  EXPECT_NE(bad2.reason.find("Ks + Q_tau"), std::string::npos);
  expectInputError([&] { softPositionMap(s.Q_tau, K, S.topRows(5)); }, "S", "8 joint entries");
  expectInputError([&] { adaptiveForceMap(s.Q_tau, K.topRows(3), S.transpose()); }, "Ka", "expected 8x8");
}

}  // namespace
}  // namespace bioaware::grasp
