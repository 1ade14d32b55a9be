// The PISA/IIT SoftHand model: the YAML, FK of the equal-angle rolling pairs against poses
// computed by hand, R·q and the free closure along the first synergy, and bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "bioaware/grasp/softhand.hpp"
#include "bioaware/kinematics/forward_kinematics.hpp"
#include "bioaware/kinematics/tendons.hpp"
#include "softhand_fixture.hpp"
#include "test_util.hpp"


namespace bioaware::grasp {
namespace {

namespace kin = bioaware::kinematics;

std::string modelText() {
  std::ifstream in(test::softHandModelPath());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SoftHand, NineteenJointsAsThirtyThreeDhRows) {
  const SoftHandModel& m = test::softHandModel();
  EXPECT_EQ(m.joints(), 19);
  EXPECT_EQ(m.hand.nq, 4 * 7 + 5);
  ASSERT_EQ(m.hand.fingers.size(), 5u);
  EXPECT_EQ(m.hand.fingers[0].name, "thumb");
  EXPECT_EQ(m.hand.fingers[0].dofs(), 3);
  for (std::size_t f = 1; f < 5; ++f) EXPECT_EQ(m.hand.fingers[f].dofs(), 4);
  // Every rolling joint drives exactly two DH rows by half its angle each.
  for (const auto& f : m.hand.fingers) {
    for (int d = 1; d < f.dofs(); ++d) {
      EXPECT_EQ((f.S.col(d).array() == 0.5).count(), 2) << f.name << " joint " << d;
      EXPECT_NEAR(f.S.col(d).sum(), 1.0, 1e-15);
    }
  }
}

// A long finger in its own flexion plane: with abduction 0 the DH chain is planar, each
// half-joint turning by θ/2; the tip is Σ a_k (cos φ_k, sin φ_k) with φ_k the running sum.
TEST(SoftHand, LongFingerTipMatchesThePlanarChainByHand) {
  const SoftHandModel& m = test::softHandModel();
  const kin::Finger& index = m.hand.fingers[1];
  const double th[3] = {0.7, 1.1, 0.4};  // MCP, PIP, DIP
  Eigen::VectorXd q(4);
  q << 0.0, th[0], th[1], th[2];
  const Eigen::VectorXd qdh = index.S * q;
  const Eigen::Vector3d tip = kin::fingertipPosition(index, qdh);
  // In the base frame (x along the finger at rest), the flexion plane is x–(±y after the
  // −90° abduction twist); compute the planar chain and compare the distances from the base.
  double along = 0, up = 0, phi = 0;
  for (int k = 1; k < 7; ++k) {
    phi += th[(k - 1) / 2] / 2;
    along += index.dh[static_cast<std::size_t>(k)].a_m * std::cos(phi);
    up += index.dh[static_cast<std::size_t>(k)].a_m * std::sin(phi);
  }
  const Eigen::Vector3d base = index.X_PB.translation();
  // Palm frame: the finger points along +y at rest and curls towards +z.
  EXPECT_NEAR(tip.x() - base.x(), 0.0, 1e-12);
  EXPECT_NEAR(tip.y() - base.y(), along, 1e-12);
  EXPECT_NEAR(tip.z() - base.z(), up, 1e-12);
  // A rolling joint keeps its two half angles equal: the two frames after a pair differ by
  // exactly θ about the joint axis.
  kin::FingerData data(index);
  kin::fingerForwardKinematics(index, data, qdh);
  const Eigen::Matrix3d rel = data.frames[1].R.transpose() * data.frames[3].R;
  EXPECT_NEAR(std::atan2(rel(1, 0), rel(0, 0)), th[0], 1e-12);
}

TEST(SoftHand, ThumbStandsPerpendicularToThePalmAndCurlsTowardsTheFingers) {
  const SoftHandModel& m = test::softHandModel();
  const kin::Finger& thumb = m.hand.fingers[0];
  const Eigen::Vector3d base = thumb.X_PB.translation();
  double length = thumb.dh[0].d_m;
  for (int k = 1; k < 5; ++k) length += thumb.dh[static_cast<std::size_t>(k)].a_m;
  const Eigen::Vector3d rest = kin::fingertipPosition(thumb, Eigen::VectorXd::Zero(5));
  EXPECT_TRUE(test::matricesNear(rest - base, Eigen::Vector3d(0, 0, length), 1e-12));
  // MCP at 90° (45° + 45°): the distal part horizontal towards +y at the MCP's height.
  Eigen::VectorXd q(3);
  q << 0, M_PI / 2, 0;
  const Eigen::Vector3d tip = kin::fingertipPosition(thumb, thumb.S * q);
  const double d1 = thumb.dh[0].d_m, two_rho = thumb.dh[1].a_m;
  const double beyond = thumb.dh[2].a_m + thumb.dh[3].a_m + thumb.dh[4].a_m;
  // Half 1 at 45°: 2ρ at 45°; then the rest at 90°.
  const Eigen::Vector3d expect(0, two_rho * std::sin(M_PI / 4) + beyond, d1 + two_rho * std::cos(M_PI / 4));
  EXPECT_TRUE(test::matricesNear(tip - base, expect, 1e-12));
}

TEST(SoftHand, SynergyFromPulleyRadiiClosesAlongTheFirstSynergy) {
  const SoftHandModel& m = test::softHandModel();
  // R·q is the tendon travel: one rolling joint at θ takes up r θ.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(19);
  q[4] = 0.5;  // index MCP
  EXPECT_NEAR(m.R.dot(q), 0.008 * 0.5, 1e-15);
  // The free closure q = Ka⁻¹ Rᵀ T is the synergy's pose at T_full (2.33): the band biases
  // of the YAML are rounded to 0.1 µm, so to 1e-4.
  const Eigen::VectorXd at100 = freeClosurePose(m, m.full_closure_tension_N);
  EXPECT_NEAR(m.full_closure_tension_N, 20.0, 1e-3);
  EXPECT_LT((at100 - m.first_synergy_pose).norm() / m.first_synergy_pose.norm(), 1e-4);
  // Linear below the limits, and the travel at 100 % is R q.
  EXPECT_TRUE(test::matricesNear(freeClosurePose(m, 5.0), at100 * 0.25, 1e-5));
  // The travel at 100 % is R q plus the tendon's own stretch T / k_tendon, in series.
  EXPECT_NEAR(m.full_closure_tendon_m, m.R.dot(at100) + m.full_closure_tension_N / m.tendon_stiffness_N_per_m, 1e-9);
  EXPECT_NEAR(m.freeTendonStiffness(), m.full_closure_tension_N / m.full_closure_tendon_m, 1e-9);
  double compliance = 1.0 / m.tendon_stiffness_N_per_m;
  for (int i = 0; i < 19; ++i) compliance += m.R[i] * m.R[i] / m.ka[i];
  EXPECT_NEAR(m.freeTendonStiffness(), 1.0 / compliance, 1e-9);
  EXPECT_NEAR(tendonFromClosure(m, 50), 0.5 * m.full_closure_tendon_m, 1e-15);
  EXPECT_NEAR(closureFromOutputAngle(m, outputAngleFromClosure(m, 37.0)), 37.0, 1e-12);
  // Pulleys 6–8 mm, mean about 7 mm (thesis 2.2.2).
  double mean = 0;
  int crossed = 0;
  for (int i = 0; i < 19; ++i) {
    if (m.R[i] > 0) {
      EXPECT_GE(m.R[i], 0.006 - 1e-12);
      EXPECT_LE(m.R[i], 0.008 + 1e-12);
      mean += m.R[i];
      ++crossed;
    }
  }
  EXPECT_NEAR(mean / crossed, 0.007, 0.0002);
}

TEST(SoftHand, NoTendonRoutingForTheServoMaps) {
  test::expectInputError([] { kin::servoAnglesFromDofs(test::softHandModel().hand, Eigen::VectorXd::Zero(19)); }, "hand", "tendon routing");
}

TEST(SoftHand, BadInputsNameTheField) {
  const std::string text = modelText();
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    return t;
  };
  test::expectInputError([&] { parseSoftHand(with("band_stiffness_N_per_m: 4000", "band_stiffness_N_per_m: -1"), "x"); },
                         "band_stiffness_N_per_m", "-1");
  test::expectInputError([&] { parseSoftHand(with("gear_efficiency: 0.6", "gear_efficiency: 1.6"), "x"); },
                         "gear_efficiency", "1.6");
  test::expectInputError([&] { parseSoftHand(with("pulley_radius_mm: [6, 7, 6,", "pulley_radius_mm: [6, 7,"), "x"); },
                         "pulley_radius_mm", "");
  test::expectInputError([&] { parseSoftHand(with("spool_radius_mm: 10", "spool_radius_mm: 0"), "x"); }, "spool_radius_mm", "");
}

}  // namespace
}  // namespace bioaware::grasp
