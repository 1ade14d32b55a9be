// SoftHand grasps of the thesis's objects: closing until contact and the quasi-static forces,
// checked against the equilibrium equations written out here, the geometry of the contacts
// against FK, the affine dependence on the tension, and the closure loop on the grasp.
#include <gtest/gtest.h>

#include <cmath>

#include "bioaware/grasp/softhand_grasp.hpp"
#include "bioaware/kinematics/forward_kinematics.hpp"
#include "test_util.hpp"

#ifndef BIOAWARE_SOURCE_DIR
#define BIOAWARE_SOURCE_DIR "."
#endif

namespace bioaware::grasp {
namespace {

namespace kin = bioaware::kinematics;

const SoftHandModel& model() {
  static const SoftHandModel m = loadSoftHand(std::string(BIOAWARE_SOURCE_DIR) + "/models/hands/pisa_iit_softhand.yaml");
  return m;
}

TEST(SoftHandGrasp, CylinderDistanceByHand) {
  CylinderObject o;
  o.center = {0, 0, 0};
  o.axis = {1, 0, 0};
  o.radius_m = 0.02;
  o.height_m = 0.1;
  Eigen::Vector3d s, n;
  EXPECT_NEAR(cylinderDistance(o, {0.01, 0, 0.05}, s, n), 0.03, 1e-15);  // beside the side
  EXPECT_TRUE(test::matricesNear(n, Eigen::Vector3d(0, 0, 1), 1e-15));
  EXPECT_TRUE(test::matricesNear(s, Eigen::Vector3d(0.01, 0, 0.02), 1e-15));
  EXPECT_NEAR(cylinderDistance(o, {0.08, 0, 0}, s, n), 0.03, 1e-15);  // beyond a face
  EXPECT_TRUE(test::matricesNear(n, Eigen::Vector3d(1, 0, 0), 1e-15));
  EXPECT_NEAR(cylinderDistance(o, {0.08, 0.03, 0.04}, s, n), std::hypot(0.03, 0.03), 1e-15);  // beyond the rim
  EXPECT_NEAR(cylinderDistance(o, {0.0, 0.005, 0}, s, n), -0.015, 1e-15);  // inside, nearer the side
  EXPECT_NEAR(cylinderDistance(o, {0.045, 0.0, 0.001}, s, n), -0.005, 1e-15);  // inside, nearer a face
  EXPECT_TRUE(test::matricesNear(n, Eigen::Vector3d(1, 0, 0), 1e-15));
}

class ThesisObjects : public ::testing::TestWithParam<int> {
 protected:
  CylinderObject object() const { return GetParam() == 0 ? thesisCylinder(model()) : thesisDisk(model()); }
};

TEST_P(ThesisObjects, ForcesBalanceTheObjectAndTheJoints) {
  const SoftHandModel& m = model();
  const CylinderObject o = object();
  const double T = 60;
  const SoftHandGraspResult r = graspObject(m, o, T);
  ASSERT_EQ(r.status, QuasiStaticStatus::kOk);
  ASSERT_GE(r.contacts.size(), 4u);
  // (2.2) without external wrench, written out: Σ f_i = 0 and Σ (p_i − o) × f_i = 0.
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < r.contacts.size(); ++i) {
    const Eigen::Vector3d fi = r.f.segment<3>(3 * static_cast<Eigen::Index>(i));
    F += fi;
    M += (r.contacts[i].point - o.center).cross(fi);
  }
  EXPECT_LT(F.norm(), 1e-9 * T);
  EXPECT_LT(M.norm(), 1e-9 * T);
  // The joints: tendon torque R_i T = band torque ka_i q_i + contact torque (Jᵀ f)_i.
  const Eigen::VectorXd q = r.q_contact + r.dq;
  const Eigen::VectorXd contact_torque = r.J.transpose() * r.f;
  for (int i = 0; i < m.joints(); ++i) EXPECT_NEAR(m.R[i] * T, m.ka[i] * q[i] + contact_torque[i], 1e-9) << i;
  EXPECT_LT(r.force_balance_residual_N, 1e-9 * T);
  EXPECT_LT(r.joint_balance_residual_Nm, 1e-9);
  // The contacts press: the palm carries what the fingers push.
  EXPECT_EQ(r.opening_contacts, 0);
  EXPECT_GT(r.squeeze_N, 0);
  EXPECT_GT(r.holding_torque_friction_Nm, 0);
}

TEST_P(ThesisObjects, ContactsLieOnTheObjectAndOnTheirLinks) {
  const SoftHandModel& m = model();
  const CylinderObject o = object();
  const SoftHandGraspResult r = graspObject(m, o, 40);
  const Eigen::VectorXd qdh = dhAngles(m, r.q_contact);
  for (const auto& c : r.contacts) {
    Eigen::Vector3d s, n;
    EXPECT_NEAR(cylinderDistance(o, c.point, s, n), 0, 1e-12);
    const Eigen::Vector3d v = c.point - o.center;
    const bool edge = std::abs(std::abs(v.dot(o.axis)) - 0.5 * o.height_m) < 1e-9 &&
                      std::abs((v - v.dot(o.axis) * o.axis).norm() - o.radius_m) < 1e-9;
    if (edge) EXPECT_GT(c.normal.dot(-n), 0);  // on the rim the normal is the approach direction
    else EXPECT_NEAR(c.normal.dot(-n), 1, 1e-9);
    if (c.finger < 0) continue;
    // The link's spine (FK) passes one link radius from the contact point (to the bisection's 1 µm).
    const kin::Finger& f = m.hand.fingers[static_cast<std::size_t>(c.finger)];
    kin::FingerData d(f);
    kin::fingerForwardKinematics(f, d, qdh.segment(f.joint_offset, f.joints()));
    const Eigen::Vector3d a = d.frames[static_cast<std::size_t>(c.link - 1)].p, b = d.frames[static_cast<std::size_t>(c.link)].p;
    const double t = std::clamp((c.point - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    EXPECT_NEAR((a + t * (b - a) - c.point).norm(), m.link_radius_m, 2e-4) << f.name << " link " << c.link;
    EXPECT_GT(c.tension_N, 0);
    EXPECT_LT(c.tension_N, 40);
  }
  // Joints that never stopped are on the free closure.
  const Eigen::VectorXd free = freeClosurePose(m, 40);
  for (int i = 0; i < m.joints(); ++i) {
    if (std::isinf(r.freeze_tension_N[i])) EXPECT_NEAR(r.q_contact[i], free[i], 1e-15);
    else EXPECT_LE(r.q_contact[i], free[i] + 1e-12);
  }
}

TEST_P(ThesisObjects, ForcesAreAffineInTheTensionPastTheLastContact) {
  const SoftHandModel& m = model();
  const CylinderObject o = object();
  const SoftHandGraspResult a = graspObject(m, o, 40), b = graspObject(m, o, 80), c = graspObject(m, o, 140);
  ASSERT_EQ(a.contacts.size(), c.contacts.size());
  EXPECT_TRUE(test::matricesNear(c.f, a.f + (140.0 - 40.0) / (80.0 - 40.0) * (b.f - a.f), 1e-9));
  EXPECT_NEAR(c.tendon_travel_m - a.tendon_travel_m, (140.0 - 40.0) / a.tendon_stiffness_N_per_m, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(CylinderAndDisk, ThesisObjects, ::testing::Values(0, 1));

TEST(SoftHandGrasp, ClosureLoopOnTheGraspSettlesOnTheTendonLoad) {
  const SoftHandModel& m = model();
  const SoftHandGraspResult g = graspObject(m, thesisCylinder(m), m.motor.stallOutputTorque() / m.spool_radius_m);
  const TendonLoad load = graspTendonLoad(m, g);
  // The load table passes through the closing poses and continues with the grasp stiffness.
  EXPECT_NEAR(load.tension(load.z_m[10]), load.T_N[10], 1e-12);
  const double z_last = load.z_m[TendonLoad::kMaxPoints - 2];
  EXPECT_NEAR(load.tension(z_last + 1e-3) - load.tension(z_last), g.tendon_stiffness_N_per_m * 1e-3, 1e-9);
  ClosureLoop loop;
  for (int k = 0; k < 15000; ++k) closureStep(m, load, loop, 100);
  const double expect = load.tension(tendonFromClosure(m, 100));
  ASSERT_LT(expect, m.motor.stallOutputTorque() / m.spool_radius_m);
  EXPECT_NEAR(loop.tension_N, expect, 0.01 * expect);
}

TEST(SoftHandGrasp, BadInputs) {
  const SoftHandModel& m = model();
  test::expectInputError([&] { graspObject(m, thesisCylinder(m), 0); }, "tension_N", "positive");
  CylinderObject inside = thesisCylinder(m);
  inside.center.z() = 0;
  test::expectInputError([&] { graspObject(m, inside, 10); }, "object", "overlaps the open hand");
  CylinderObject far = thesisCylinder(m);
  far.center.z() = 1.0;
  test::expectInputError([&] { graspObject(m, far, 10); }, "tension_N", "without touching");
}

}  // namespace
}  // namespace bioaware::grasp
