// The maps (2.25)–(2.34): each map's synergy reproduces the other's δq; the thesis's
// conditions (2.30), (2.34) refuse; the constructive position/force maps succeed.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "bioaware/grasp/synergy_maps.hpp"
#include "grasp_fixtures.hpp"
#include "test_util.hpp"

namespace bioaware::grasp {
namespace {

using bioaware::test::matricesNear;

class SynergyMaps : public ::testing::Test {
 protected:
  std::mt19937 rng{31};
  GraspLinearization g = test::randomGrasp(3, 8, rng, true);
  Eigen::MatrixXd Q = solveQuasiStatic(g).Q_tau;
  Eigen::MatrixXd Ks = test::randomSpd(8, 0.5, 3.0, rng);
  Eigen::MatrixXd Ka = test::randomSpd(8, 0.5, 3.0, rng);
  Eigen::MatrixXd S = test::randomMatrix(8, 2, rng);
  Eigen::MatrixXd Rgiven = test::randomMatrix(2, 8, rng);
  double alpha = 0.7, beta = -1.3;
};

TEST_F(SynergyMaps, ForceControlledAdaptiveImitatesSoftBothControls) {
  for (const SynergyMap& soft : {softPositionMap(Q, Ks, S), softForceMap(Q, Ks, S)}) {  // (2.25)
    ASSERT_TRUE(soft.ok()) << soft.reason;
    const MapResult R = adaptiveFromSoftForceControlled(soft.dq_per_input, Ka, Q, alpha);  // (2.27)
    ASSERT_TRUE(R.ok());
    const SynergyMap adaptive = adaptiveForceMap(Q, Ka, R.matrix);
    const Eigen::VectorXd dsigma = test::randomMatrix(2, 1, rng, 0.05);
    // (2.26): the same δq with δη = δσ / α.
    EXPECT_TRUE(matricesNear(adaptive.dq_per_input * (dsigma / alpha), soft.dq_per_input * dsigma, 1e-10));
  }
}

TEST_F(SynergyMaps, EqualStiffnessMapIsGraspIndependent) {
  // (2.33): with Ks = Ka = Kq, Rᵀ = α Kq S imitates S on every grasp.
  const Eigen::MatrixXd R = adaptiveFromSoftEqualStiffness(S, Ks, alpha);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::MatrixXd Qt = solveQuasiStatic(test::randomGrasp(2 + trial, 8, rng, trial == 2)).Q_tau;
    const SynergyMap soft = softPositionMap(Qt, Ks, S);
    const SynergyMap adaptive = adaptiveForceMap(Qt, Ks, R);
    ASSERT_TRUE(soft.ok() && adaptive.ok());
    EXPECT_TRUE(matricesNear(adaptive.dq_per_input, alpha * soft.dq_per_input, 1e-10));
  }
}

TEST_F(SynergyMaps, PositionControlledSoftImitatesAdaptiveBothControls) {
  for (const SynergyMap& adaptive : {adaptiveForceMap(Q, Ka, Rgiven), adaptivePositionMap(Q, Ka, Rgiven)}) {  // (2.31)
    ASSERT_TRUE(adaptive.ok());
    const MapResult S2 = softFromAdaptivePositionControlled(adaptive.dq_per_input, Ks, Q, beta);  // (2.32)
    ASSERT_TRUE(S2.ok());
    const SynergyMap soft = softPositionMap(Q, Ks, S2.matrix);
    EXPECT_TRUE(matricesNear(soft.dq_per_input, beta * adaptive.dq_per_input, 1e-10));
  }
}

TEST_F(SynergyMaps, ThesisConditionsRefuseUnderActuatedHands) {
  const SynergyMap soft = softPositionMap(Q, Ks, S);
  const MapResult c230 = thesisCondition230(soft.dq_per_input, Rgiven, alpha);
  EXPECT_EQ(c230.status, SynergyStatus::Impossible);
  EXPECT_NE(c230.reason.find("rank 2"), std::string::npos) << c230.reason;
  const SynergyMap adaptive = adaptiveForceMap(Q, Ka, Rgiven);
  const MapResult c234 = thesisCondition234(adaptive.dq_per_input, S, Q, beta);
  EXPECT_EQ(c234.status, SynergyStatus::Impossible);
  EXPECT_NE(c234.reason.find("(2.34)"), std::string::npos);
  // Fully actuated (#σ = #q): (2.30) can hold, R = Ŝ⁻¹/α.
  const Eigen::MatrixXd Sfull = test::randomMatrix(8, 8, rng) + 3 * Eigen::MatrixXd::Identity(8, 8);
  const Eigen::MatrixXd Sh = softPositionMap(Q, Ks, Sfull).dq_per_input;
  EXPECT_TRUE(thesisCondition230(Sh, Sh.inverse() / alpha, alpha).ok());
}

TEST_F(SynergyMaps, PositionControlledAdaptiveImitatesSoftDespiteTwoThirty) {
  // The thesis reads (2.30) as necessary; it is only sufficient. R below is not Ŝ⁻¹ yet
  // reproduces (2.28) exactly for this grasp.
  const SynergyMap soft = softPositionMap(Q, Ks, S);
  const MapResult R = adaptiveFromSoftPositionControlled(soft.dq_per_input, Ka, Q, alpha);
  ASSERT_TRUE(R.ok()) << R.reason;
  const SynergyMap adaptive = adaptivePositionMap(Q, Ka, R.matrix);
  ASSERT_TRUE(adaptive.ok());
  EXPECT_TRUE(matricesNear(adaptive.dq_per_input, alpha * soft.dq_per_input, 1e-9));
  EXPECT_EQ(thesisCondition230(soft.dq_per_input, R.matrix, alpha).status, SynergyStatus::Impossible);
  // Dependent synergies are refused.
  Eigen::MatrixXd dependent = soft.dq_per_input;
  dependent.col(1) = 2 * dependent.col(0);
  EXPECT_EQ(adaptiveFromSoftPositionControlled(dependent, Ka, Q, alpha).status, SynergyStatus::Singular);
}

TEST_F(SynergyMaps, ForceControlledSoftImitatesAdaptiveOnlyWithContactStiffness) {
  const SynergyMap adaptive = adaptiveForceMap(Q, Ka, Rgiven);
  const MapResult S2 = softFromAdaptiveForceControlled(adaptive.dq_per_input, Ks, Q, beta);
  ASSERT_TRUE(S2.ok()) << S2.reason;
  const SynergyMap soft = softForceMap(Q, Ks, S2.matrix);
  ASSERT_TRUE(soft.ok()) << soft.reason;
  EXPECT_TRUE(matricesNear(soft.dq_per_input, beta * adaptive.dq_per_input, 1e-9));
  // A free hand (Qτ = 0): no force-controlled soft synergy fixes any displacement.
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(8, 8);
  const MapResult refused =
      softFromAdaptiveForceControlled(adaptiveForceMap(zero, Ka, Rgiven).dq_per_input, Ks, zero, beta);
  EXPECT_EQ(refused.status, SynergyStatus::Impossible);
  EXPECT_NE(refused.reason.find("singular"), std::string::npos);
}

}  // namespace
}  // namespace bioaware::grasp
