// FK against transforms derived by hand and Jacobians against central finite differences.
#include "bioaware/kinematics/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "alloc_count.hpp"
#include "hand_fixture.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::kinematics;

namespace {

Finger planarFinger(std::vector<double> lengths) {
  Finger f;
  f.name = "planar";
  for (double a : lengths) f.dh.push_back({a, 0, 0, 0});
  const int n = static_cast<int>(lengths.size());
  f.joint_limits_rad = Eigen::MatrixX2d::Constant(n, 2, 0.0);
  f.joint_limits_rad.col(0).setConstant(-M_PI);
  f.joint_limits_rad.col(1).setConstant(M_PI);
  f.S = Eigen::MatrixXd::Identity(n, n);
  f.dof_limits_rad = f.joint_limits_rad;
  return f;
}

Eigen::Isometry3d dhByAxes(const DhRow& r, double q) {
  // Independent of the closed-form matrix: the four elementary motions composed by Eigen.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(r.theta_offset_rad + q, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0, 0, r.d_m));
  T.translate(Eigen::Vector3d(r.a_m, 0, 0));
  T.rotate(Eigen::AngleAxisd(r.alpha_rad, Eigen::Vector3d::UnitX()));
  return T;
}

Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

TEST(ForwardKinematics, PlanarTwoLinkByHand) {
  const Finger f = planarFinger({0.05, 0.03});
  FingerData d(f);
  const double q1 = 0.4, q2 = 0.7;
  fingerForwardKinematics(f, d, Eigen::Vector2d(q1, q2));
  const Eigen::Vector3d expected(0.05 * std::cos(q1) + 0.03 * std::cos(q1 + q2),
                                 0.05 * std::sin(q1) + 0.03 * std::sin(q1 + q2), 0.0);
  EXPECT_TRUE(test::matricesNear(d.tip(2).p, expected, 1e-15));
  EXPECT_NEAR(std::atan2(d.tip(2).R(1, 0), d.tip(2).R(0, 0)), q1 + q2, 1e-15);
}

TEST(ForwardKinematics, EveryFrameMatchesElementaryMotions) {
  const HandModel& hand = test::theFirstHand();
  std::mt19937 rng(7);
  for (const Finger& f : hand.fingers) {
    FingerData d(f);
    const Eigen::VectorXd q = f.S * test::randomDofs(f, rng);
    fingerForwardKinematics(f, d, q);
    Eigen::Isometry3d T = f.X_PB;
    for (int i = 0; i < f.joints(); ++i) {
      T = T * dhByAxes(f.dh[static_cast<std::size_t>(i)], q[i]);
      EXPECT_TRUE(test::matricesNear(d.frames[static_cast<std::size_t>(i) + 1].matrix(), T.matrix(), 1e-14))
          << f.name << " frame " << i + 1;
    }
  }
}

TEST(ForwardKinematics, RestPoseOfTheFirstHand) {
  // At q = 0 every long finger points along +y of the palm: its tip is its MCP position
  // plus the sum of its link lengths (Cardan offset included), derived from the YAML.
  const HandModel& hand = test::theFirstHand();
  const Eigen::Vector3d index_tip = fingertipPosition(hand.fingers[1], Eigen::VectorXd::Zero(4));
  EXPECT_TRUE(test::matricesNear(index_tip, Eigen::Vector3d(0.028, 0.045 + 0.005 + 0.0504 + 0.0272 + 0.0184, 0), 1e-12));
  const Eigen::Vector3d medium_tip = fingertipPosition(hand.fingers[2], Eigen::VectorXd::Zero(3));
  EXPECT_TRUE(test::matricesNear(medium_tip, Eigen::Vector3d(0.009, 0.048 + 0.0526 + 0.0323 + 0.0205, 0), 1e-12));
  // Flexion curls towards the grasping side (+z) for every finger.
  for (const Finger& f : hand.fingers) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(f.joints());
    q[f.joints() - 2] = 0.5;
    EXPECT_GT(fingertipPosition(f, q).z(), 0.005) << f.name;
  }
}

TEST(ForwardKinematics, JacobianMatchesCentralDifferences) {
  const HandModel& hand = test::theFirstHand();
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    for (const Finger& f : hand.fingers) {
      FingerData d(f), dp(f), dm(f);
      const Eigen::VectorXd q = f.S * test::randomDofs(f, rng);
      fingerForwardKinematics(f, d, q);
      fingerJacobian(f, d);
      const int n = f.joints();
      Eigen::MatrixXd fd(6, n);
      for (int i = 0; i < n; ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        fingerForwardKinematics(f, dp, qp);
        fingerForwardKinematics(f, dm, qm);
        fd.block<3, 1>(0, i) = (dp.tip(n).p - dm.tip(n).p) / (2 * h);
        fd.block<3, 1>(3, i) = rotationLog(dp.tip(n).R * dm.tip(n).R.transpose()) / (2 * h);
      }
      // Central differences err by O(h²·|p'''|) plus rounding O(eps/h): ~1e-10 here.
      ASSERT_TRUE(test::matricesNear(Eigen::MatrixXd(d.J), fd, 1e-8)) << f.name;
      ASSERT_TRUE(test::matricesNear(Eigen::MatrixXd(d.J_sigma), Eigen::MatrixXd(d.J * f.S), 1e-15));
    }
  }
}

TEST(ForwardKinematics, ActuatedJacobianMatchesDifferencesInSigma) {
  const HandModel& hand = test::theFirstHand();
  std::mt19937 rng(5);
  const double h = 1e-6;
  for (const Finger& f : hand.fingers) {
    FingerData d(f);
    const Eigen::VectorXd s = test::randomDofs(f, rng);
    fingerForwardKinematics(f, d, f.S * s);
    fingerJacobian(f, d);
    for (int c = 0; c < f.dofs(); ++c) {
      Eigen::VectorXd sp = s, sm = s;
      sp[c] += h;
      sm[c] -= h;
      const Eigen::Vector3d fd = (fingertipPosition(f, f.S * sp) - fingertipPosition(f, f.S * sm)) / (2 * h);
      EXPECT_TRUE(test::matricesNear(d.J_sigma.block<3, 1>(0, c), fd, 1e-8)) << f.name << " dof " << c;
    }
  }
}

TEST(ForwardKinematics, HandLevelAndNoAllocation) {
  const HandModel& hand = test::theFirstHand();
  ASSERT_EQ(hand.nq, 20);
  ASSERT_EQ(hand.nu, 16);
  HandData data(hand);
  std::mt19937 rng(3);
  Eigen::VectorXd sigma(hand.nu);
  for (const Finger& f : hand.fingers) sigma.segment(f.dof_offset, f.dofs()) = test::randomDofs(f, rng);
  const Eigen::VectorXd q = hand.jointsFromDofs(sigma);
  // The count needs the interposer; the checks below run in the sanitizer tree too.
  if (test::kAllocationCounting) {
    EXPECT_EQ(test::countAllocations([&] { handForwardKinematics(hand, data, q); }), 0);
  } else {
    handForwardKinematics(hand, data, q);
  }
  for (std::size_t k = 0; k < hand.fingers.size(); ++k) {
    const Finger& f = hand.fingers[k];
    EXPECT_TRUE(test::matricesNear(data.fingers[k].tip(f.joints()).p,
                                   fingertipPosition(f, q.segment(f.joint_offset, f.joints())), 0.0));
  }
  test::expectInputError([&] { handForwardKinematics(hand, data, Eigen::VectorXd::Zero(19)); }, "q_joints", "expected 20");
}
