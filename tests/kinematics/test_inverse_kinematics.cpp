// IK: random round trips per finger and method, unreachable targets, the fictitious link,
// the joint-limit task (1.24)–(1.26) and whole-hand solves.
#include "bioaware/kinematics/inverse_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include "hand_fixture.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::kinematics;

namespace {

Eigen::VectorXd restPose(const Finger& f) { return f.restDofs(); }

void expectWithinLimits(const Finger& f, const IkResult& r) {
  for (int c = 0; c < f.dofs(); ++c) {
    EXPECT_GE(r.sigma[c], f.dof_limits_rad(c, 0));
    EXPECT_LE(r.sigma[c], f.dof_limits_rad(c, 1));
  }
  for (int j = 0; j < f.joints(); ++j) {
    EXPECT_GE(r.q[j], f.joint_limits_rad(j, 0) - 1e-12);
    EXPECT_LE(r.q[j], f.joint_limits_rad(j, 1) + 1e-12);
  }
}

/// (method, closed-form start on): the CLIK alone and seeded by planar_chain.hpp.
class RoundTrip : public ::testing::TestWithParam<std::tuple<IkMethod, bool>> {};

}  // namespace

TEST_P(RoundTrip, ThousandRandomReachableTargetsPerFinger) {
  const HandModel& hand = test::theFirstHand();
  IkOptions o;
  o.method = std::get<0>(GetParam());
  o.closed_form = std::get<1>(GetParam());
  std::mt19937 rng(2024);
  for (const Finger& f : hand.fingers) {
    FingerData d(f);
    int converged = 0;
    const int trials = 1000;
    for (int t = 0; t < trials; ++t) {
      const Eigen::Vector3d target = fingertipPosition(f, f.S * test::randomDofs(f, rng));
      const IkResult r = solveFingerIk(f, d, target, restPose(f), o);
      expectWithinLimits(f, r);
      // The residual and the point reached are re-derived independently of the solver.
      const Eigen::Vector3d reached = fingertipPosition(f, f.S * r.sigma);
      EXPECT_NEAR(r.residual_m, (target - reached).norm(), 1e-12);
      EXPECT_TRUE(test::matricesNear(r.position_m, reached, 1e-12));
      if (r.status == IkStatus::Converged) {
        ++converged;
        EXPECT_LE((target - reached).norm(), o.tolerance_m);
      } else {
        EXPECT_GT(r.residual_m, o.tolerance_m);  // a miss is reported as one
      }
    }
    EXPECT_GE(converged, 995) << f.name << " with " << toString(o.method) << (o.closed_form ? " (closed-form start)" : "")
                              << ": " << converged << "/" << trials;
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, RoundTrip,
                         ::testing::Combine(::testing::Values(IkMethod::Pinv, IkMethod::Dls, IkMethod::Fictitious, IkMethod::Synergy),
                                            ::testing::Bool()),
                         [](const auto& info) {
                           return std::string(toString(std::get<0>(info.param))) + (std::get<1>(info.param) ? "_closed_form" : "_clik");
                         });

TEST(InverseKinematics, UnreachableTargetGivesTheClosestPoint) {
  const HandModel& hand = test::theFirstHand();
  const Finger& f = hand.fingers[static_cast<std::size_t>(hand.fingerIndex("index"))];
  FingerData d(f);
  const Eigen::Vector3d target(0.028, 0.40, 0.0);  // 25 cm beyond the straight finger
  for (IkMethod m : {IkMethod::Pinv, IkMethod::Dls, IkMethod::Fictitious, IkMethod::Synergy}) {
    IkOptions o;
    o.method = m;
    const IkResult r = solveFingerIk(f, d, target, restPose(f), o);
    EXPECT_EQ(r.status, IkStatus::Unreachable) << toString(m);
    // Brute force over the DoF box: nothing is closer than the returned point (by 1e-6 m).
    std::mt19937 rng(1);
    double best = 1e9;
    for (int k = 0; k < 20000; ++k) best = std::min(best, (target - fingertipPosition(f, f.S * test::randomDofs(f, rng))).norm());
    EXPECT_LE(r.residual_m, best + 1e-6) << toString(m);
    expectWithinLimits(f, r);
  }
  // Behind the palm, inside no finger's reach: unreachable too.
  const IkResult r = solveFingerIk(f, d, Eigen::Vector3d(0.028, 0.10, -0.05), restPose(f));
  EXPECT_EQ(r.status, IkStatus::Unreachable);
}

TEST(InverseKinematics, MaxIterationsWhenStoppedWhileImproving) {
  const HandModel& hand = test::theFirstHand();
  const Finger& f = hand.fingers[1];
  FingerData d(f);
  IkOptions o;
  o.max_iterations = 1;
  o.restarts = 0;
  o.closed_form = false;  // the CLIK's own budget (the closed form would start on the answer)
  Eigen::Vector3d target = fingertipPosition(f, f.S * Eigen::Vector3d(0.2, 1.2, 1.0));
  const IkResult r = solveFingerIk(f, d, target, restPose(f), o);
  EXPECT_EQ(r.status, IkStatus::MaxIterations);
  EXPECT_EQ(r.iterations, 1);
}

TEST(InverseKinematics, HistoryDecreasesToTheTolerance) {
  const HandModel& hand = test::theFirstHand();
  const Finger& f = hand.fingers[0];
  FingerData d(f);
  IkOptions o;
  o.record_history = true;
  const Eigen::Vector3d target = fingertipPosition(f, f.S * Eigen::Vector4d(0.1164, 1.0472, 1.5708, 1.2392));
  const IkResult r = solveFingerIk(f, d, target, restPose(f), o);
  ASSERT_EQ(r.status, IkStatus::Converged);
  ASSERT_GE(r.error_history_m.size(), 2u);
  for (std::size_t i = 1; i < r.error_history_m.size(); ++i) EXPECT_LT(r.error_history_m[i], r.error_history_m[i - 1]);
  EXPECT_LE(r.error_history_m.back(), 1e-6);
}

TEST(FictitiousLink, EqualLengthsGiveTheThesisClosedForm) {
  // (1.16)–(1.17) with q4 = k q3: a34 = 2 a3 cos(q4/2), q34 = q3 (1 + k/2).
  const double a = 0.03, k = 2.0 / 3.0;
  for (double s : {0.0, 0.3, 0.9, 1.5}) {
    const FictitiousLink f = fictitiousLink(a, a, k, s);
    EXPECT_NEAR(f.a34_m, 2 * a * std::cos(k * s / 2), 1e-15);
    EXPECT_NEAR(f.q34_rad, s * (1 + k / 2), 1e-15);
    EXPECT_NEAR(sigmaFromFictitiousAngle(a, a, k, f.q34_rad), s, 1e-14);
  }
}

TEST(FictitiousLink, UnequalLengthsEndWhereThePairEnds) {
  const double a3 = 0.0272, a4 = 0.0184, k = 2.0 / 3.0;
  for (double s : {0.0, 0.4, 1.1, 1.57}) {
    const FictitiousLink f = fictitiousLink(a3, a4, k, s);
    const Eigen::Vector2d pair(a3 * std::cos(s) + a4 * std::cos(s + k * s), a3 * std::sin(s) + a4 * std::sin(s + k * s));
    const Eigen::Vector2d link(f.a34_m * std::cos(f.q34_rad), f.a34_m * std::sin(f.q34_rad));
    EXPECT_TRUE(test::matricesNear(pair, link, 1e-16));
    EXPECT_NEAR(sigmaFromFictitiousAngle(a3, a4, k, f.q34_rad), s, 1e-13);
  }
}

TEST(InverseKinematics, MethodsAgreeOnNonRedundantFingers) {
  // Index (3 DoF for a 3-D point) has one solution in its limits near a target: every
  // method lands on the same σ.
  const HandModel& hand = test::theFirstHand();
  const Finger& f = hand.fingers[1];
  FingerData d(f);
  const Eigen::Vector3d sigma_true(0.15, 0.7, 0.9);
  const Eigen::Vector3d target = fingertipPosition(f, f.S * sigma_true);
  for (IkMethod m : {IkMethod::Pinv, IkMethod::Dls, IkMethod::Fictitious, IkMethod::Synergy}) {
    IkOptions o;
    o.method = m;
    o.tolerance_m = 1e-10;
    const IkResult r = solveFingerIk(f, d, target, restPose(f), o);
    ASSERT_EQ(r.status, IkStatus::Converged) << toString(m);
    EXPECT_TRUE(test::matricesNear(r.sigma, Eigen::VectorXd(sigma_true), 1e-6)) << toString(m);
  }
}

TEST(JointLimitTask, GradientMatchesDifferencesAndKeepsAwayFromLimits) {
  const HandModel& hand = test::theFirstHand();
  const Finger& thumb = hand.fingers[0];
  std::mt19937 rng(9);
  const Eigen::VectorXd s = test::randomDofs(thumb, rng);
  const Eigen::VectorXd g = jointLimitGradient(thumb, s);
  for (int c = 0; c < thumb.dofs(); ++c) {
    Eigen::VectorXd sp = s, sm = s;
    sp[c] += 1e-6;
    sm[c] -= 1e-6;
    EXPECT_NEAR(g[c], (jointLimitDistance(thumb, sp) - jointLimitDistance(thumb, sm)) / 2e-6, 1e-8);
  }
  // Midpoint is the maximum (w = 0); the corners are the minimum −1/8.
  Eigen::VectorXd mid = (thumb.dof_limits_rad.col(0) + thumb.dof_limits_rad.col(1)) / 2;
  EXPECT_NEAR(jointLimitDistance(thumb, mid), 0.0, 1e-15);
  EXPECT_NEAR(jointLimitDistance(thumb, thumb.dof_limits_rad.col(0)), -0.125, 1e-15);

  // (1.24) on the redundant thumb ends farther from the limits than (1.23) alone.
  FingerData d(thumb);
  double w_pinv = 0, w_synergy = 0;
  int both = 0;
  for (int t = 0; t < 200; ++t) {
    const Eigen::Vector3d target = fingertipPosition(thumb, thumb.S * test::randomDofs(thumb, rng));
    IkOptions a, b;
    a.method = IkMethod::Pinv;
    b.method = IkMethod::Synergy;
    const IkResult ra = solveFingerIk(thumb, d, target, Eigen::VectorXd::Zero(4), a);
    const IkResult rb = solveFingerIk(thumb, d, target, Eigen::VectorXd::Zero(4), b);
    if (ra.status != IkStatus::Converged || rb.status != IkStatus::Converged) continue;
    w_pinv += jointLimitDistance(thumb, ra.sigma);
    w_synergy += jointLimitDistance(thumb, rb.sigma);
    ++both;
  }
  ASSERT_GT(both, 190);
  EXPECT_GT(w_pinv / both, w_synergy / both);
}

TEST(InverseKinematics, WholeHandAtOnceAndBadInput) {
  const HandModel& hand = test::theFirstHand();
  HandData data(hand);
  std::mt19937 rng(4);
  std::map<std::string, Eigen::Vector3d> targets;
  Eigen::VectorXd truth(hand.nu);
  for (const Finger& f : hand.fingers) {
    truth.segment(f.dof_offset, f.dofs()) = test::randomDofs(f, rng);
    targets[f.name] = fingertipPosition(f, f.S * truth.segment(f.dof_offset, f.dofs()));
  }
  const HandIkResult r = solveHandIk(hand, data, targets, Eigen::VectorXd::Zero(hand.nu));
  EXPECT_EQ(r.status, IkStatus::Converged);
  EXPECT_EQ(r.fingers.size(), 5u);
  for (const Finger& f : hand.fingers) {
    const Eigen::Vector3d reached = fingertipPosition(f, f.S * r.sigma.segment(f.dof_offset, f.dofs()));
    EXPECT_LE((reached - targets[f.name]).norm(), 1e-6) << f.name;
  }
  test::expectInputError([&] { solveHandIk(hand, data, {{"sixth", Eigen::Vector3d::Zero()}}, Eigen::VectorXd::Zero(16)); },
                         "finger", "sixth");
  test::expectInputError([&] { solveFingerIk(hand.fingers[1], data.fingers[1], Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(2)); },
                         "start", "3 actuated DoF");
  test::expectInputError([] { parseIkMethod("newton"); }, "method", "newton");
}
