// The closed-form fingertip IK (planar_chain.hpp): the structure found in each finger, exact
// round trips checked by the independent DH forward kinematics, the chains it refuses.
#include "bioaware/kinematics/planar_chain.hpp"

#include <gtest/gtest.h>

#include <random>

#include "alloc_count.hpp"
#include "bioaware/kinematics/forward_kinematics.hpp"
#include "bioaware/kinematics/inverse_kinematics.hpp"
#include "hand_fixture.hpp"

using namespace bioaware;
using namespace bioaware::kinematics;

namespace {

const Finger& finger(const char* name) {
  const HandModel& hand = test::theFirstHand();
  return hand.fingers[static_cast<std::size_t>(hand.fingerIndex(name))];
}

/// The frame the chain hangs from at σ, by the library's FK.
Frame baseFrame(const Finger& f, const PlanarChain& c, const Eigen::VectorXd& sigma) {
  FingerData d(f);
  fingerForwardKinematics(f, d, f.S * sigma);
  return d.frames[static_cast<std::size_t>(c.prefix)];
}

/// A one-finger model from its DH rows (a, α°, d, θ°), S and limits, through the YAML loader.
Finger customFinger(const std::string& dh, const std::string& synergy, const std::string& joint_limits,
                    const std::string& dof_limits) {
  const std::string yaml = "name: t\nservo: {model: x, range_deg: 180, speed_deg_per_s: 60}\nfingers:\n"
                           "  - name: f\n    base: {position_m: [0, 0, 0], rpy_deg: [0, 0, 0]}\n    dh: " + dh +
                           "\n    joint_limits_deg: " + joint_limits + "\n    synergy: " + synergy +
                           "\n    dof_limits_deg: " + dof_limits + "\n";
  return parseHandModel(yaml, "custom").fingers[0];
}

}  // namespace

TEST(PlanarChain, FindsTheStructureOfEachFinger) {
  struct Expect {
    const char* name;
    int prefix, abduction, first, dof_a, dof_b;
  };
  for (const Expect& e : {Expect{"thumb", 1, 1, 2, 2, 3}, Expect{"index", 0, 0, 1, 1, 2}, Expect{"medium", 0, -1, 0, 0, 1},
                          Expect{"ring", 0, 0, 1, 1, 2}, Expect{"little", 1, 1, 2, 2, 3}}) {
    const PlanarChain c = analysePlanarChain(finger(e.name));
    ASSERT_TRUE(c.present) << e.name;
    EXPECT_EQ(c.prefix, e.prefix) << e.name;
    EXPECT_EQ(c.abduction, e.abduction) << e.name;
    EXPECT_EQ(c.first, e.first) << e.name;
    EXPECT_EQ(c.dof_a, e.dof_a) << e.name;
    EXPECT_EQ(c.dof_b, e.dof_b) << e.name;
  }
  // The index's coupled distal pair (1.21): q4 = (2/3) σ_b, so F's last term turns at 1 + 2/3.
  const PlanarChain index = analysePlanarChain(finger("index"));
  EXPECT_EQ(index.terms, 3);
  EXPECT_DOUBLE_EQ(index.C[1], 1.0);
  EXPECT_NEAR(index.C[2], 5.0 / 3.0, 1e-15);
}

TEST(PlanarChain, ClosedFormReachesRandomTargetsExactly) {
  std::mt19937 rng(11);
  for (const Finger& f : test::theFirstHand().fingers) {
    const PlanarChain c = analysePlanarChain(f);
    int solved = 0;
    for (int t = 0; t < 1000; ++t) {
      const Eigen::VectorXd truth = test::randomDofs(f, rng);
      const Eigen::Vector3d target = fingertipPosition(f, f.S * truth);
      // The start holds the prefix (palm arch) at the truth and is elsewhere at the rest pose.
      FingerDofs start = f.restDofs();
      for (int k = 0; k < f.dofs(); ++k) {
        if (k != c.dof_a && k != c.dof_b && k != c.dof_c) start[k] = truth[k];
      }
      const Frame base = baseFrame(f, c, truth);
      FingerDofs sigma;
      if (!planarClosedForm(f, c, base.R, base.p, target, start, sigma)) continue;
      ++solved;
      for (int k = 0; k < f.dofs(); ++k) {
        EXPECT_GE(sigma[k], f.dof_limits_rad(k, 0));
        EXPECT_LE(sigma[k], f.dof_limits_rad(k, 1));
      }
      // Checked by the DH forward kinematics, which the closed form does not call.
      EXPECT_LT((fingertipPosition(f, f.S * Eigen::VectorXd(sigma)) - target).norm(), 1e-12) << f.name;
      // Within these limits the flexion chain has one elbow: the truth comes back.
      EXPECT_LT((Eigen::VectorXd(sigma) - truth).cwiseAbs().maxCoeff(), 1e-8) << f.name;
    }
    EXPECT_EQ(solved, 1000) << f.name;
  }
}

TEST(PlanarChain, NoSolutionOutsideTheReachOrTheLimits) {
  const Finger& f = finger("index");
  const PlanarChain c = analysePlanarChain(f);
  FingerDofs sigma, start = f.restDofs();
  const Eigen::Matrix3d R = f.X_PB.linear();
  const Eigen::Vector3d p = f.X_PB.translation();
  EXPECT_FALSE(planarClosedForm(f, c, R, p, Eigen::Vector3d(0.028, 0.40, 0.0), start, sigma));  // beyond reach
  // Reachable by the chain only with the abduction at 60°, beyond its ±20°.
  const Eigen::Vector3d outside = fingertipPosition(f, f.S * Eigen::Vector3d(60 * M_PI / 180, 0.5, 0.5));
  EXPECT_FALSE(planarClosedForm(f, c, R, p, outside, start, sigma));
  // Those targets still go to the CLIK, which reports them unreachable.
  FingerData d(f);
  EXPECT_EQ(solveFingerIk(f, d, outside, f.restDofs()).status, IkStatus::Unreachable);
}

TEST(PlanarChain, RefusesChainsItCannotSolve) {
  const std::string lim3 = "[[0, 90], [0, 90], [0, 90]]";
  // Three independent planar joints: one DoF too many for the plane's two equations.
  EXPECT_FALSE(analysePlanarChain(customFinger("[{a_m: 0.05, alpha_deg: 0, d_m: 0, theta_offset_deg: 0}, "
                                               "{a_m: 0.03, alpha_deg: 0, d_m: 0, theta_offset_deg: 0}, "
                                               "{a_m: 0.02, alpha_deg: 0, d_m: 0, theta_offset_deg: 0}]",
                                               "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]", lim3, lim3))
                   .present);
  // A twisted middle row (α = 30°): no common plane.
  EXPECT_FALSE(analysePlanarChain(customFinger("[{a_m: 0.05, alpha_deg: 0, d_m: 0, theta_offset_deg: 0}, "
                                               "{a_m: 0.03, alpha_deg: 30, d_m: 0, theta_offset_deg: 0}, "
                                               "{a_m: 0.02, alpha_deg: 0, d_m: 0, theta_offset_deg: 0}]",
                                               "[[1, 0], [0, 1], [0, 0.5]]", lim3, "[[0, 90], [0, 90]]"))
                   .present);
  // The planar pair driven by one DoF together (a power grasp synergy): not two parameters.
  EXPECT_FALSE(analysePlanarChain(customFinger("[{a_m: 0.05, alpha_deg: 0, d_m: 0, theta_offset_deg: 0}, "
                                               "{a_m: 0.03, alpha_deg: 0, d_m: 0, theta_offset_deg: 0}]",
                                               "[[1], [1]]", "[[0, 90], [0, 90]]", "[[0, 90]]"))
                   .present);
}

TEST(PlanarChain, ClosedFormStartAgreesWithTheIterativeSolve) {
  // On the non-redundant index both starts land on the same σ for every method.
  const Finger& f = finger("index");
  FingerData d(f);
  std::mt19937 rng(5);
  for (IkMethod m : {IkMethod::Pinv, IkMethod::Dls, IkMethod::Fictitious, IkMethod::Synergy}) {
    for (int t = 0; t < 50; ++t) {
      const Eigen::Vector3d target = fingertipPosition(f, f.S * test::randomDofs(f, rng));
      IkOptions closed, iterative;
      closed.method = iterative.method = m;
      closed.tolerance_m = iterative.tolerance_m = 1e-10;
      iterative.closed_form = false;
      const IkResult a = solveFingerIk(f, d, target, f.restDofs(), closed);
      const IkResult b = solveFingerIk(f, d, target, f.restDofs(), iterative);
      ASSERT_EQ(a.status, IkStatus::Converged);
      ASSERT_EQ(b.status, IkStatus::Converged);
      EXPECT_TRUE(a.closed_form);
      EXPECT_FALSE(b.closed_form);
      EXPECT_EQ(a.iterations, 0);  // the closed form's start is already within the tolerance
      EXPECT_LT((a.sigma - b.sigma).cwiseAbs().maxCoeff(), 1e-6) << toString(m);
    }
  }
  // The redundant thumb keeps the joint-limit task (1.24) of pinv: no closed-form start there.
  const Finger& thumb = finger("thumb");
  FingerData dt(thumb);
  const Eigen::Vector3d target = fingertipPosition(thumb, thumb.S * Eigen::Vector4d(0.2, 0.6, 0.8, 0.5));
  IkOptions pinv;
  pinv.method = IkMethod::Pinv;
  EXPECT_FALSE(solveFingerIk(thumb, dt, target, thumb.restDofs(), pinv).closed_form);
  pinv.method = IkMethod::Synergy;
  EXPECT_TRUE(solveFingerIk(thumb, dt, target, Eigen::Vector4d(0.2, 0, 0, 0), pinv).closed_form);
}

TEST(PlanarChain, ClosedFormAllocatesNothing) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  const Finger& f = finger("ring");
  const PlanarChain c = analysePlanarChain(f);
  const Eigen::Vector3d target = fingertipPosition(f, f.S * Eigen::Vector3d(0.1, 0.8, 0.6));
  const Eigen::Matrix3d R = f.X_PB.linear();
  const Eigen::Vector3d p = f.X_PB.translation();
  const FingerDofs start = f.restDofs();
  FingerDofs sigma(3);
  bool ok = false;
  EXPECT_EQ(test::countAllocations([&] { ok = planarClosedForm(f, c, R, p, target, start, sigma); }), 0);
  EXPECT_TRUE(ok);
}
