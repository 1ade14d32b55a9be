// The workspace (allocation-free) solves against the allocating ones: (2.7) from
// solveQuasiStatic(grasp, workspace, out), (2.14) from softPositionResponse, (2.8) into a
// preallocated response; general and diagonal Kc, with and without U and Ω.
#include <gtest/gtest.h>

#include <random>

#include "alloc_count.hpp"
#include "bioaware/grasp/quasistatic.hpp"
#include "bioaware/grasp/synergies.hpp"
#include "grasp_fixtures.hpp"
#include "test_util.hpp"

namespace bioaware::grasp {
namespace {

using bioaware::test::matricesNear;

void expectSame(const QuasiStaticSolution& a, const QuasiStaticSolution& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.rank, b.rank);
  const auto near = [](const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
    return matricesNear(x, y, 1e-12 * std::max(1.0, y.cwiseAbs().maxCoeff()));
  };
  EXPECT_TRUE(near(a.W_tau, b.W_tau));
  EXPECT_TRUE(near(a.Q_tau, b.Q_tau));
  EXPECT_TRUE(near(a.W_f, b.W_f));
  EXPECT_TRUE(near(a.Q_f, b.Q_f));
  EXPECT_TRUE(near(a.W_u, b.W_u));
  EXPECT_TRUE(near(a.Q_u, b.Q_u));
}

TEST(Workspace, QuasiStaticEqualsTheAllocatingSolve) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 8; ++trial) {
    GraspLinearization g = test::randomGrasp(3 + trial % 3, 7 + trial, rng, trial % 2 == 1);
    if (trial % 4 == 2) g.U = test::randomMatrix(g.J.cols(), 6, rng, 0.2);
    if (trial % 4 == 3) g.Kc = 800.0 * Eigen::MatrixXd::Identity(g.G.cols(), g.G.cols());  // diagonal path
    QuasiStaticWorkspace ws(g.G.cols(), g.J.cols());
    QuasiStaticSolution s;
    solveQuasiStatic(g, ws, s);
    expectSame(s, solveQuasiStatic(g));
  }
}

TEST(Workspace, UnderconstrainedObjectAsTheAllocatingSolve) {
  std::mt19937 rng(8);
  GraspLinearization g = test::randomGrasp(2, 6, rng);
  g.G = g.G.leftCols(3).eval();  // one hard finger: the object can turn about it
  g.J = g.J.topRows(3).eval();
  g.Kc = g.Kc.topLeftCorner(3, 3).eval();
  QuasiStaticWorkspace ws(3, 6);
  QuasiStaticSolution s;
  solveQuasiStatic(g, ws, s);
  const QuasiStaticSolution ref = solveQuasiStatic(g);
  EXPECT_EQ(s.status, QuasiStaticStatus::ObjectUnderconstrained);
  expectSame(s, ref);
  EXPECT_EQ(s.free_object_motions.cols(), ref.free_object_motions.cols());
}

TEST(Workspace, SoftPositionResponseEqualsTheMap) {
  std::mt19937 rng(3);
  const GraspLinearization g = test::randomGrasp(4, 10, rng, true);
  const QuasiStaticSolution qs = solveQuasiStatic(g);
  const Eigen::MatrixXd Ks = 2.0 * Eigen::MatrixXd::Identity(10, 10);
  const Eigen::MatrixXd S = test::randomMatrix(10, 3, rng, 1.0);
  const Eigen::Vector3d ds(0.05, -0.02, 0.01);
  SoftPositionWorkspace ws(10);
  Eigen::VectorXd dq;
  ASSERT_EQ(softPositionResponse(qs.Q_tau, Ks, S, ds, ws, dq), SynergyStatus::Ok);
  EXPECT_TRUE(matricesNear(dq, softPositionMap(qs.Q_tau, Ks, S).dq_per_input * ds, 1e-12));
  // A singular Ks + Qτ goes through the map's rank-revealing path and says so.
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(10, 10);
  EXPECT_EQ(softPositionResponse(zero, zero, S, ds, ws, dq), SynergyStatus::Singular);
  bioaware::test::expectInputError([&] { softPositionResponse(qs.Q_tau, Ks, S, Eigen::Vector2d(1, 2), ws, dq); }, "input", "3");
}

TEST(Workspace, SolvesAllocateNothing) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  std::mt19937 rng(21);
  GraspLinearization g = test::randomGrasp(5, 20, rng, true);
  g.U = test::randomMatrix(20, 6, rng, 0.1);
  QuasiStaticWorkspace ws(g.G.cols(), g.J.cols());
  QuasiStaticSolution s;
  SoftPositionWorkspace sw(20);
  const Eigen::MatrixXd Ks = 2.0 * Eigen::MatrixXd::Identity(20, 20), S = test::randomMatrix(20, 2, rng, 1.0);
  const Eigen::Vector2d ds(0.05, -0.02);
  const Eigen::VectorXd dw = Eigen::VectorXd::Zero(6);
  Eigen::VectorXd dq;
  GraspResponse r;
  const auto once = [&] {
    solveQuasiStatic(g, ws, s);
    softPositionResponse(s.Q_tau, Ks, S, ds, sw, dq);
    graspResponse(s, dq, dw, r);
  };
  once();  // sizes the outputs
  EXPECT_EQ(s.status, QuasiStaticStatus::Ok);
  EXPECT_EQ(bioaware::test::countAllocations([&] {
              for (int k = 0; k < 10; ++k) once();
            }),
            0);
  const GraspResponse ref = graspResponse(solveQuasiStatic(g), dq, dw);
  EXPECT_TRUE(matricesNear(r.df, ref.df, 1e-9));
}

TEST(Workspace, RefusesWrongSizes) {
  std::mt19937 rng(2);
  GraspLinearization g = test::randomGrasp(3, 7, rng);
  QuasiStaticWorkspace ws(g.G.cols(), 8);
  QuasiStaticSolution s;
  bioaware::test::expectInputError([&] { solveQuasiStatic(g, ws, s); }, "J", "expected 9x8");
  bioaware::test::expectInputError([] { QuasiStaticWorkspace big(9, 200); }, "J", "200");
}

}  // namespace
}  // namespace bioaware::grasp
