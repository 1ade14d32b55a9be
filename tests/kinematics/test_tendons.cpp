// Tendon extension functions (1.1)–(1.7) against an independent isosceles-triangle form,
// and the joint ↔ servo maps inverse to each other over the whole DoF box.
#include "bioaware/kinematics/tendons.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hand_fixture.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::kinematics;

TEST(Tendons, ChordMatchesIsoscelesTriangle) {
  // a1 = a2 = a, b1 = b2 = b: A and B lie on a circle of radius r about C, so the chord is
  // 2 r sin(ACB / 2) with ACB = π − θ − 2 atan(a/b).
  TendonJoint t;
  t.a1_m = t.a2_m = 0.004;
  t.b1_m = t.b2_m = 0.006;
  const double r = std::hypot(0.004, 0.006);
  for (double th : {0.0, 0.3, 0.8, 1.2, M_PI / 2}) {
    const double acb = M_PI - th - 2 * std::atan(0.004 / 0.006);
    EXPECT_NEAR(tendonChord(t, th), 2 * r * std::sin(acb / 2), 1e-16);
  }
  EXPECT_NEAR(tendonChord(t, 0.0), 0.012, 1e-16);  // straight: AB = b1 + b2
  EXPECT_NEAR(tendonTakeUp(t, 0.0), 0.0, 1e-18);
  double prev = -1;
  for (double th = 0; th <= M_PI / 2; th += 0.01) {
    const double w = tendonTakeUp(t, th);
    EXPECT_GT(w, prev);  // flexing shortens the tendon: take-up grows monotonically
    prev = w;
    EXPECT_NEAR(jointFromTakeUp(t, w, 0, M_PI / 2, "x"), th, 1e-12);
  }
}

TEST(Tendons, RadiusJointsAreLinear) {
  TendonJoint t;
  t.kind = TendonJoint::Kind::Radius;
  t.radius_m = 0.006;
  t.sign = -1;
  EXPECT_DOUBLE_EQ(tendonTakeUp(t, 0.2), -0.0012);  // (1.6)
  EXPECT_NEAR(jointFromTakeUp(t, -0.0012, -1, 1, "x"), 0.2, 1e-15);
  test::expectInputError([&] { jointFromTakeUp(t, 0.1, -1, 1, "servo[3]"); }, "servo[3]", "outside");
}

TEST(Tendons, ServoMapsAreInverseOverTheDofBox) {
  const HandModel& hand = test::theFirstHand();
  std::mt19937 rng(17);
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::VectorXd sigma(hand.nu);
    for (const Finger& f : hand.fingers) sigma.segment(f.dof_offset, f.dofs()) = test::randomDofs(f, rng);
    const Eigen::VectorXd servo = servoAnglesFromDofs(hand, sigma);
    EXPECT_TRUE((servo.array() >= 0).all() && (servo.array() <= hand.servo.range_rad).all());
    EXPECT_TRUE(test::matricesNear(dofsFromServoAngles(hand, servo), sigma, 1e-10));
  }
  // The corners of the box (fully open, fully closed) are inside the servos' travel too.
  Eigen::VectorXd lo(hand.nu), hi(hand.nu);
  for (const Finger& f : hand.fingers) {
    lo.segment(f.dof_offset, f.dofs()) = f.dof_limits_rad.col(0);
    hi.segment(f.dof_offset, f.dofs()) = f.dof_limits_rad.col(1);
  }
  EXPECT_TRUE(test::matricesNear(dofsFromServoAngles(hand, servoAnglesFromDofs(hand, lo)), lo, 1e-10));
  EXPECT_TRUE(test::matricesNear(dofsFromServoAngles(hand, servoAnglesFromDofs(hand, hi)), hi, 1e-10));
}

TEST(Tendons, CoupledPairPullsBothJoints) {
  // The index's last DoF drives q3 and q4 = k q3: its servo angle is the sum of both
  // joints' take-up over the pulley radius (1.5), from the servo offset.
  const HandModel& hand = test::theFirstHand();
  const Finger& index = hand.fingers[1];
  Eigen::VectorXd sigma = Eigen::VectorXd::Zero(hand.nu);
  const double s = 0.8;
  sigma[index.dof_offset + 2] = s;
  const Eigen::VectorXd servo = servoAnglesFromDofs(hand, sigma);
  const double k = index.S(3, 2);
  const double expected = index.servo_offset_rad[2] +
                          (tendonTakeUp(index.tendons[2], s) + tendonTakeUp(index.tendons[3], k * s)) / index.pulley_radius_m[2];
  EXPECT_NEAR(servo[index.dof_offset + 2], expected, 1e-15);
}

TEST(Tendons, RangeChecksAndMoveTime) {
  const HandModel& hand = test::theFirstHand();
  Eigen::VectorXd sigma = Eigen::VectorXd::Zero(hand.nu);
  sigma[5] = 2.0;  // index proximal beyond 90°
  test::expectInputError([&] { servoAnglesFromDofs(hand, sigma); }, "q[5]", "outside the DoF limits");
  test::expectInputError([&] { servoAnglesFromDofs(hand, Eigen::VectorXd::Zero(15)); }, "q", "expected 16");
  Eigen::VectorXd servo = servoAnglesFromDofs(hand, Eigen::VectorXd::Zero(hand.nu));
  servo[2] = 4.0;  // beyond 180°
  test::expectInputError([&] { dofsFromServoAngles(hand, servo); }, "servo[2]", "outside the servo");
  servo[2] = 0.0;  // inside the servo but takes up less than the DoF's rest needs
  test::expectInputError([&] { dofsFromServoAngles(hand, servo); }, "servo[2]", "");
  // 90° at 60°/s: 1.5 s; the slowest servo sets the time.
  Eigen::VectorXd a = Eigen::VectorXd::Zero(hand.nu), b = a;
  b[3] = M_PI / 2;
  b[4] = 0.1;
  EXPECT_NEAR(servoMoveTime(hand, a, b), 1.5, 1e-12);
}
