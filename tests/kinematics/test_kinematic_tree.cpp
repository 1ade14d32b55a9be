// Kinematic trees: the DH hands' trees against DH FK and J·S (1e-12), point Jacobians against
// finite differences on a tree with branches, mimics, prismatic joints and odd axes, validation
// errors, no allocation, and the tree IK.
#include "bioaware/kinematics/kinematic_tree.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "alloc_count.hpp"
#include "hand_fixture.hpp"
#include "bioaware/kinematics/tree_ik.hpp"
#include "tree_fixture.hpp"

using namespace bioaware;
using namespace bioaware::kinematics;
using bioaware::test::matricesNear;

namespace {

/// A tree with everything at once: a branch at link a, a prismatic joint on a tilted axis, a
/// mimic of a mimic, an unlimited revolute, fixed frames.
KinematicTree oddTree() {
  KinematicTree t;
  t.name = "odd";
  const auto link = [&](const std::string& name, int parent, const std::string& joint, JointType type,
                        const Eigen::Vector3d& p, const Eigen::Vector3d& rpy, const Eigen::Vector3d& axis) {
    TreeLink l;
    l.name = name;
    l.parent = parent;
    l.joint.name = joint;
    l.joint.type = type;
    l.joint.X_PJ.translation() = p;
    l.joint.X_PJ.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX())).toRotationMatrix();
    l.joint.axis = axis;
    l.joint.limited = type != JointType::Fixed;
    l.joint.lower_SI = -1.5;
    l.joint.upper_SI = 1.5;
    t.links.push_back(l);
    return static_cast<int>(t.links.size()) - 1;
  };
  TreeLink base;
  base.name = "base";
  t.links.push_back(base);
  const int a = link("a", 0, "ja", JointType::Revolute, {0.01, 0.02, 0.1}, {0.3, -0.2, 0.5}, {1, 2, 3});
  const int b = link("b", a, "jb", JointType::Prismatic, {0.05, 0, 0}, {0, 0.4, 0}, {1, 1, 0});
  link("b_tip", b, "jb_tip", JointType::Fixed, {0, 0.03, 0.01}, {0.1, 0.2, 0.3}, {0, 0, 1});
  const int c = link("c", a, "jc", JointType::Revolute, {0, -0.04, 0.02}, {-0.7, 0, 1.1}, {0, -1, 0.2});
  t.links[static_cast<std::size_t>(c)].joint.mimic_of = "ja";
  t.links[static_cast<std::size_t>(c)].joint.multiplier = -0.7;
  t.links[static_cast<std::size_t>(c)].joint.offset_SI = 0.05;
  const int d = link("d", c, "jd", JointType::Revolute, {0.03, 0.01, 0}, {0, 0, 0}, {0.2, 0.3, -1});
  t.links[static_cast<std::size_t>(d)].joint.mimic_of = "jc";
  t.links[static_cast<std::size_t>(d)].joint.multiplier = 2.0;
  t.links[static_cast<std::size_t>(d)].joint.offset_SI = -0.1;
  const int e = link("e", d, "je", JointType::Revolute, {0.02, 0, 0.02}, {1.0, 0.5, 0}, {0, 0, 1});
  t.links[static_cast<std::size_t>(e)].joint.limited = false;
  link("e_tip", e, "je_tip", JointType::Fixed, {0.015, 0.005, 0}, {0, 0, 0}, {0, 0, 1});
  finalizeTree(t, "odd");
  return t;
}

}  // namespace

TEST(KinematicTree, DhHandsConvertToTreesWithTheSameFramesAndJacobians) {
  std::mt19937 rng(17);
  for (const std::string stem : {"the_first_hand", "pisa_iit_softhand"}) {
    const HandFile& h = test::yamlHand(stem);
    const HandModel& hand = *h.dh;
    const KinematicTree& tree = h.tree;
    // The coordinates are the DoF masters: one per actuated DoF.
    ASSERT_EQ(tree.nq, hand.nu) << stem;
    // dq_tree/dσ, column by column (the map is linear).
    Eigen::MatrixXd G(tree.nq, hand.nu);
    for (int d = 0; d < hand.nu; ++d) {
      G.col(d) = treeCoordinatesFromHandJoints(hand, tree, hand.jointsFromDofs(Eigen::VectorXd::Unit(hand.nu, d)));
    }
    HandData dh(hand);
    TreeData td(tree);
    Eigen::MatrixXd J(6, tree.nq);
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::VectorXd sigma(hand.nu);
      for (const Finger& f : hand.fingers) sigma.segment(f.dof_offset, f.dofs()) = test::randomDofs(f, rng);
      const Eigen::VectorXd q_dh = hand.jointsFromDofs(sigma);
      handForwardKinematics(hand, dh, q_dh);
      treeForwardKinematics(tree, td, treeCoordinatesFromHandJoints(hand, tree, q_dh));
      for (std::size_t k = 0; k < hand.fingers.size(); ++k) {
        const Finger& f = hand.fingers[k];
        const FingerData& fd = dh.fingers[k];
        for (int i = 1; i <= f.joints(); ++i) {
          const int l = tree.linkIndex(f.name + "_link" + std::to_string(i));
          // Link i is DH frame i−1 turned by q_i about its z.
          const Eigen::Matrix3d R = fd.frames[static_cast<std::size_t>(i - 1)].R *
                                    Eigen::AngleAxisd(q_dh[f.joint_offset + i - 1], Eigen::Vector3d::UnitZ()).toRotationMatrix();
          EXPECT_TRUE(matricesNear(td.X[static_cast<std::size_t>(l)].p, fd.frames[static_cast<std::size_t>(i - 1)].p, 1e-12)) << f.name << i;
          EXPECT_TRUE(matricesNear(td.X[static_cast<std::size_t>(l)].R, R, 1e-12)) << f.name << i;
        }
        const int tip = tree.linkIndex(f.name + "_tip");
        EXPECT_TRUE(matricesNear(td.X[static_cast<std::size_t>(tip)].p, fd.tip(f.joints()).p, 1e-12)) << f.name;
        EXPECT_TRUE(matricesNear(td.X[static_cast<std::size_t>(tip)].R, fd.tip(f.joints()).R, 1e-12)) << f.name;
        // (1.23): the tree's J (per coordinate) times dq/dσ is the DH hand's J·S.
        treeJacobian(tree, td, tip, Eigen::Vector3d::Zero(), J);
        const Eigen::MatrixXd JS = (J * G).middleCols(f.dof_offset, f.dofs());
        EXPECT_TRUE(matricesNear(JS, fd.J_sigma, 1e-12)) << f.name;
      }
    }
  }
}

TEST(KinematicTree, SoftHandRollingHalvesAreMimicPairs) {
  const KinematicTree& t = test::yamlHand("pisa_iit_softhand").tree;
  const TreeJoint& second = t.links[static_cast<std::size_t>(t.linkIndex("index_link3"))].joint;
  EXPECT_EQ(second.name, "index_j3");
  EXPECT_EQ(second.mimic_of, "index_j2");
  EXPECT_DOUBLE_EQ(second.multiplier, 1.0);
  // The master's limits: the joint's own [0, 45°] and half the DoF's [0, 90°].
  const TreeJoint& master = t.links[static_cast<std::size_t>(t.linkIndex("index_link2"))].joint;
  EXPECT_NEAR(master.upper_SI, M_PI / 4, 1e-15);
  const auto names = t.jointNames();
  ASSERT_EQ(names.size(), 19u);
  EXPECT_EQ(names[0], "thumb_j1");
  EXPECT_EQ(names[1], "thumb_j2");
  EXPECT_EQ(names[2], "thumb_j4");
  const KinematicTree& first = test::yamlHand("the_first_hand").tree;
  EXPECT_EQ(first.links[static_cast<std::size_t>(first.linkIndex("index_link4"))].joint.mimic_of, "index_j3");
  EXPECT_NEAR(first.links[static_cast<std::size_t>(first.linkIndex("index_link4"))].joint.multiplier, 2.0 / 3.0, 1e-15);
}

TEST(KinematicTree, PointJacobianMatchesFiniteDifferences) {
  const KinematicTree t = oddTree();
  ASSERT_EQ(t.nq, 3);  // ja, jb, je: jc and jd are mimics
  std::mt19937 rng(3);
  TreeData data(t);
  Eigen::MatrixXd J(6, t.nq);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = test::randomCoordinates(t, rng);
    for (const std::string name : {"b_tip", "e_tip", "d", "a"}) {
      const int link = t.linkIndex(name);
      const Eigen::Vector3d p_L(0.004, -0.002, 0.007);
      treeForwardKinematics(t, data, q);
      treeJacobian(t, data, link, p_L, J);
      const Eigen::Matrix3d R0 = data.X[static_cast<std::size_t>(link)].R;
      for (int c = 0; c < t.nq; ++c) {
        Eigen::VectorXd qp = q, qm = q;
        qp[c] += h;
        qm[c] -= h;
        treeForwardKinematics(t, data, qp);
        const Eigen::Vector3d pp = treePoint(data, link, p_L);
        const Eigen::Matrix3d Rp = data.X[static_cast<std::size_t>(link)].R;
        treeForwardKinematics(t, data, qm);
        const Eigen::Vector3d pm = treePoint(data, link, p_L);
        const Eigen::Matrix3d Rm = data.X[static_cast<std::size_t>(link)].R;
        EXPECT_TRUE(matricesNear(J.block<3, 1>(0, c), (pp - pm) / (2 * h), 1e-8)) << name << " col " << c;
        // ω from dR Rᵀ (skew-symmetric): (R(q+h) − R(q−h)) / 2h · R(q)ᵀ.
        const Eigen::Matrix3d W = (Rp - Rm) / (2 * h) * R0.transpose();
        EXPECT_TRUE(matricesNear(J.block<3, 1>(3, c), Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0)), 1e-8)) << name << " col " << c;
      }
    }
  }
}

TEST(KinematicTree, ForwardKinematicsAndJacobiansAllocateNothing) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  const KinematicTree& t = test::yamlHand("the_first_hand").tree;
  TreeData data(t);
  Eigen::MatrixXd J(6, t.nq), Jp(3, t.nq);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(t.nq, 0.2);
  const int tip = t.linkIndex("index_tip");
  const long n = test::countAllocations([&] {
    for (int k = 0; k < 10; ++k) {
      treeForwardKinematics(t, data, q);
      treeJacobian(t, data, tip, Eigen::Vector3d(0.001, 0, 0), J);
      treePositionJacobian(t, data, tip, Eigen::Vector3d::Zero(), Jp);
    }
  });
  EXPECT_EQ(n, 0);
}

TEST(KinematicTree, ValidationNamesTheJointOrLink) {
  const auto broken = [](const std::function<void(KinematicTree&)>& edit) {
    return [edit] {
      KinematicTree t = oddTree();
      edit(t);
      finalizeTree(t, "odd");
    };
  };
  test::expectInputError(broken([](KinematicTree& t) { t.links[2].joint.axis.setZero(); }), "joint 'jb' axis", "non-zero");
  test::expectInputError(broken([](KinematicTree& t) { t.links[4].joint.mimic_of = "nope"; }), "joint 'jc' mimic", "unknown master joint 'nope'");
  test::expectInputError(broken([](KinematicTree& t) {
                           t.links[1].joint.mimic_of = "jd";  // ja → jd → jc → ja
                         }),
                         "mimic", "loops");
  test::expectInputError(broken([](KinematicTree& t) { t.links[3].name = "a"; }), "link 'a'", "duplicate link name");
  test::expectInputError(broken([](KinematicTree& t) { t.links[2].parent = 5; }), "link 'b'", "parent must come before");
  test::expectInputError(broken([](KinematicTree& t) {
                           t.links[1].joint.lower_SI = 1;
                           t.links[1].joint.upper_SI = 0;
                         }),
                         "joint 'ja' limits", "lower 1 > upper 0");
  test::expectInputError([] { oddTree().linkIndex("zz", "contacts[0].link"); }, "contacts[0].link", "unknown link 'zz'");
}

TEST(TreeIk, ReachesRandomFingertipTargetsOfTheFirstHand) {
  const HandFile& h = test::yamlHand("the_first_hand");
  const KinematicTree& t = h.tree;
  TreeData data(t);
  std::mt19937 rng(5);
  for (const std::string finger : {"index", "thumb", "little"}) {
    const int tip = t.linkIndex(finger + "_tip");
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q_goal = test::randomCoordinates(t, rng);
      treeForwardKinematics(t, data, q_goal);
      const Eigen::Vector3d target = treePoint(data, tip, Eigen::Vector3d::Zero());
      const Eigen::VectorXd start = t.coordinateLimits().rowwise().mean();
      const TreeIkResult r = solveTreeIk(t, data, tip, Eigen::Vector3d::Zero(), target, start);
      EXPECT_EQ(r.status, IkStatus::Converged) << finger << " trial " << trial << " residual " << r.residual_m;
      // The answer is a real pose: FK at it reaches the target, within the limits.
      treeForwardKinematics(t, data, r.q);
      EXPECT_LT((treePoint(data, tip, Eigen::Vector3d::Zero()) - target).norm(), 1e-6);
      const Eigen::MatrixX2d L = t.coordinateLimits();
      for (int c = 0; c < t.nq; ++c) {
        EXPECT_GE(r.q[c], L(c, 0) - 1e-12);
        EXPECT_LE(r.q[c], L(c, 1) + 1e-12);
      }
    }
  }
}

TEST(TreeIk, UnreachableTargetGivesTheClosestPoint) {
  const KinematicTree& t = test::yamlHand("the_first_hand").tree;
  TreeData data(t);
  const int tip = t.linkIndex("index_tip");
  const TreeIkResult r = solveTreeIk(t, data, tip, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1.0, 0), Eigen::VectorXd::Zero(t.nq));
  EXPECT_EQ(r.status, IkStatus::Unreachable);
  EXPECT_GT(r.residual_m, 0.8);
  test::expectInputError([&] { solveTreeIk(t, data, tip, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(3)); },
                         "start", "expected 16 joint values");
}
