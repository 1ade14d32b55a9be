// SoftHand grasps of the thesis's objects: closing until contact and the quasi-static forces,
// checked against the equilibrium equations written out here, the geometry of the contacts
// against FK, the affine dependence on the tension, and the closure loop on the grasp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bioaware/grasp/softhand_grasp.hpp"
#include "bioaware/kinematics/forward_kinematics.hpp"
#include "softhand_fixture.hpp"
#include "test_util.hpp"


namespace bioaware::grasp {
namespace {

namespace kin = bioaware::kinematics;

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
  CylinderObject object() const { return GetParam() == 0 ? thesisCylinder(test::softHandModel()) : thesisDisk(test::softHandModel()); }
};

TEST_P(ThesisObjects, ForcesBalanceTheObjectAndTheJoints) {
  const SoftHandModel& m = test::softHandModel();
  const CylinderObject o = object();
  const double T = 60;
  const SoftHandGraspResult r = graspObject(m, o, T);
  ASSERT_EQ(r.status, QuasiStaticStatus::Ok);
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
  // The joints: tendon torque R_i T = band torque ka_i q_i + contact torque (Jᵀ f)_i, or,
  // on a joint standing at a limit, the difference is what its stop holds: it must push
  // the joint into the limit, never pull it off.
  const Eigen::VectorXd q = r.q_contact + r.dq;
  const Eigen::VectorXd contact_torque = r.J.transpose() * r.f;
  int at_limit = 0;
  for (const auto& f : m.hand.fingers) {
    for (int d = 0; d < f.dofs(); ++d) {
      const int i = f.dof_offset + d;
      const double lo = f.dof_limits_rad(d, 0), hi = f.dof_limits_rad(d, 1);
      EXPECT_GE(q[i], lo - 1e-12) << i;
      EXPECT_LE(q[i], hi + 1e-12) << i;
      const double stop = m.R[i] * T - m.ka[i] * q[i] - contact_torque[i];
      if (std::abs(q[i] - hi) < 1e-12 && std::abs(stop) > 1e-9) {
        EXPECT_GT(stop, 0) << i;
        ++at_limit;
      } else if (std::abs(q[i] - lo) < 1e-12 && std::abs(stop) > 1e-9) {
        EXPECT_LT(stop, 0) << i;
        ++at_limit;
      } else {
        EXPECT_NEAR(stop, 0, 1e-9) << i;
      }
    }
  }
  EXPECT_EQ(at_limit, r.joints_at_limit);
  EXPECT_LT(r.force_balance_residual_N, 1e-9 * T);
  EXPECT_LT(r.joint_balance_residual_Nm, 1e-9);
  // Contacts only push; a released one carries nothing.
  int released = 0;
  for (Eigen::Index i = 0; i < r.normal_force.size(); ++i) {
    EXPECT_GE(r.normal_force[i], -1e-9) << i;
    if (r.f.segment<3>(3 * i).norm() < 1e-12) ++released;
  }
  EXPECT_EQ(released, r.opening_contacts);
  EXPECT_LT(r.opening_contacts, static_cast<int>(r.contacts.size()) / 2);
  if (!o.palm_points.empty()) { EXPECT_GT(r.squeeze_N, 0); }  // the palm carries what the fingers push
  EXPECT_GT(r.holding_torque_friction_Nm, 0);
}

TEST_P(ThesisObjects, ContactsLieOnTheObjectAndOnTheirLinks) {
  const SoftHandModel& m = test::softHandModel();
  const CylinderObject o = object();
  const SoftHandGraspResult r = graspObject(m, o, 40);
  const Eigen::VectorXd qdh = dhAngles(m, r.q_contact);
  for (const auto& c : r.contacts) {
    Eigen::Vector3d s, n;
    EXPECT_NEAR(cylinderDistance(o, c.point, s, n), 0, 1e-12);
    const Eigen::Vector3d v = c.point - o.center;
    const bool edge = std::abs(std::abs(v.dot(o.axis)) - 0.5 * o.height_m) < 1e-9 &&
                      std::abs((v - v.dot(o.axis) * o.axis).norm() - o.radius_m) < 1e-9;
    if (edge) { EXPECT_GT(c.normal.dot(-n), 0); }  // on the rim the normal is the approach direction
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
    if (std::isinf(r.freeze_tension_N[i])) { EXPECT_NEAR(r.q_contact[i], free[i], 1e-15); }
    else EXPECT_LE(r.q_contact[i], free[i] + 1e-12);
  }
}

TEST_P(ThesisObjects, ForcesAreAffineInTheTensionWhileNoContactOrLimitChanges) {
  const SoftHandModel& m = test::softHandModel();
  const CylinderObject o = object();
  // The active sets change with T: test every interval [T, T + 2.5] over which they do not.
  int intervals = 0;
  for (double T = 24; T <= 60; T += 4) {
    const SoftHandGraspResult a = graspObject(m, o, T), b = graspObject(m, o, T + 1), c = graspObject(m, o, T + 2.5);
    if (a.contacts.size() != c.contacts.size() || a.joints_at_limit != c.joints_at_limit || a.joints_at_limit != b.joints_at_limit ||
        a.opening_contacts != c.opening_contacts || a.opening_contacts != b.opening_contacts) {
      continue;
    }
    ++intervals;
    EXPECT_TRUE(test::matricesNear(c.f, a.f + 2.5 * (b.f - a.f), 1e-9)) << T;
    EXPECT_NEAR(c.tendon_travel_m - a.tendon_travel_m, 2.5 / a.tendon_stiffness_N_per_m, 1e-12) << T;
  }
  EXPECT_GE(intervals, 3);
}

TEST(SoftHandGrasp, JointLimitsAndReleasedContactsStiffenTheTendon) {
  // Up to the stall tension the active sets only grow stiffer: the tendon stiffness (2.23)
  // with the series tendon never falls below its value at a lower tension, and never
  // exceeds the tendon's own stiffness.
  const SoftHandModel& m = test::softHandModel();
  for (const CylinderObject& o : {thesisCylinder(m), thesisDisk(m)}) {
    double last = 0;
    for (const double T : {30.0, 60.0, 120.0, 180.0}) {
      const SoftHandGraspResult g = graspObject(m, o, T);
      EXPECT_LE(g.tendon_stiffness_N_per_m, m.tendon_stiffness_N_per_m * (1 + 1e-12)) << o.name << " " << T;
      EXPECT_GE(g.tendon_stiffness_N_per_m, last * (1 - 1e-9)) << o.name << " " << T;
      last = g.tendon_stiffness_N_per_m;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(CylinderAndDisk, ThesisObjects, ::testing::Values(0, 1));

TEST(SoftHandGrasp, ClosureLoopOnTheGraspSettlesOnTheTendonLoad) {
  const SoftHandModel& m = test::softHandModel();
  const double stall = m.motor.stallOutputTorque() / m.spool_radius_m;
  const SoftHandGraspResult g = graspObject(m, thesisCylinder(m), stall);
  const TendonLoad load = graspTendonLoad(m, thesisCylinder(m), stall);
  // The load table passes through the closing poses, then through the quasi-static grasps:
  // at the last point the travel of the grasp at the stall tension, and between points the
  // grasp at that tension agrees with the table to the table's resolution.
  EXPECT_NEAR(load.tension(load.z_m[10]), load.T_N[10], 1e-12);
  EXPECT_NEAR(load.z_m[TendonLoad::kMaxPoints - 1], g.tendon_travel_m, 1e-12);
  const double T_mid = 0.5 * (load.T_N[50] + load.T_N[51]);
  EXPECT_NEAR(load.tension(graspObject(m, thesisCylinder(m), T_mid).tendon_travel_m), T_mid, 0.05);
  for (int k = 1; k < TendonLoad::kMaxPoints; ++k) EXPECT_GT(load.z_m[k], load.z_m[k - 1]) << k;
  // Without the driver's current limit the loop settles where the load meets 100 % travel.
  SoftHandModel unlimited = m;
  unlimited.motor.current_limit_A = std::numeric_limits<double>::infinity();
  const TendonLoad load_u = graspTendonLoad(unlimited, thesisCylinder(m), unlimited.motor.stallOutputTorque() / m.spool_radius_m);
  ClosureLoop loop;
  for (int k = 0; k < 15000; ++k) closureStep(unlimited, load_u, loop, 100);
  const double expect = load_u.tension(tendonFromClosure(m, 100));
  ASSERT_LT(expect, unlimited.motor.stallOutputTorque() / m.spool_radius_m);
  EXPECT_NEAR(loop.tension_N, expect, 0.01 * expect);
  // With it the motor stalls at k_t i_max N η / r_spool before reaching that travel.
  const double limit = m.motor.torque_constant_Nm_per_A * m.motor.current_limit_A * m.motor.gear_ratio * m.motor.gear_efficiency / m.spool_radius_m;
  EXPECT_NEAR(m.motor.stallOutputTorque() / m.spool_radius_m, limit, 1e-9);
  ASSERT_GT(expect, limit);
  const TendonLoad disk_load = graspTendonLoad(m, thesisDisk(m), limit);
  ClosureLoop limited;
  for (int k = 0; k < 15000; ++k) closureStep(m, disk_load, limited, 100);
  EXPECT_NEAR(limited.tension_N, limit, 0.01 * limit);
  EXPECT_EQ(limited.status, PidStatus::Saturated);
}

TEST(SoftHandGrasp, BadInputs) {
  const SoftHandModel& m = test::softHandModel();
  test::expectInputError([&] { graspObject(m, thesisCylinder(m), 0); }, "tendon tension", "positive");
  CylinderObject inside = thesisCylinder(m);
  inside.center.z() = 0;
  test::expectInputError([&] { graspObject(m, inside, 10); }, "object", "overlaps the open hand");
}

TEST(SoftHandGrasp, ClosingOnAirIsAResultWithoutContactOrForce) {
  const SoftHandModel& m = test::softHandModel();
  CylinderObject far = thesisCylinder(m);
  far.center.z() = 1.0;  // a metre above the palm: no link reaches it
  const double T = 10.0;
  const SoftHandGraspResult r = graspObject(m, far, T);
  EXPECT_TRUE(r.contacts.empty());
  EXPECT_EQ(r.f.size(), 0);
  EXPECT_EQ(r.total_normal_force_N, 0.0);
  EXPECT_EQ(r.holding_torque_friction_Nm, 0.0);
  // The pose is the free closure at T, and its tendon travel the free hand's.
  EXPECT_TRUE(test::matricesNear(r.q_contact, freeClosurePose(m, T), 0.0));
  EXPECT_DOUBLE_EQ(r.tendon_travel_m, m.tendonTravel(freeClosurePose(m, T), T));
  // The free hand's tendon stiffness (2.23) with Q_tau = 0 (the joints' springs, as for a
  // grasp), against a finite difference of the joints' share of the travel, R q(T).
  const double h = 1e-3;
  const double dz_dT = (m.R.dot(freeClosurePose(m, T + h)) - m.R.dot(freeClosurePose(m, T - h))) / (2 * h);
  ASSERT_GT(dz_dT, 0.0);
  EXPECT_NEAR(r.tendon_stiffness_N_per_m, 1.0 / dz_dT, 1e-6 / dz_dT);
}

}  // namespace
}  // namespace bioaware::grasp
