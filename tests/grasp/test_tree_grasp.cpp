// Grasps on kinematic trees: the same grasp of THE First Hand as a DH hand and as its tree
// (exported to URDF and read back) has the same G and J up to the coupling's chain rule, and
// the tree's Ω equals the DH hand's Ω in the tree's coordinates.
#include "bioaware/grasp/hand_grasp.hpp"

#include <gtest/gtest.h>

#include "bioaware/kinematics/hand_file.hpp"
#include "bioaware/kinematics/tree_kinematics.hpp"
#include "bioaware/kinematics/urdf.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::grasp;
namespace kin = bioaware::kinematics;
using bioaware::test::matricesNear;

namespace {

struct Fixture {
  kin::HandFile h = kin::loadHandFile(std::string(BIOAWARE_SOURCE_DIR) + "/models/hands/the_first_hand.yaml");
  kin::KinematicTree urdf = kin::parseUrdf(kin::writeUrdf(h.tree), "the_first_hand.urdf");
  /// ∂q_dh/∂q_tree (nq_dh × nq_tree): the coupling, linear.
  Eigen::MatrixXd M() const {
    const kin::HandModel& hand = *h.dh;
    Eigen::MatrixXd G(urdf.nq, hand.nu);
    for (int d = 0; d < hand.nu; ++d) {
      G.col(d) = kin::treeCoordinatesFromHandJoints(hand, h.tree, hand.jointsFromDofs(Eigen::VectorXd::Unit(hand.nu, d)));
    }
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(hand.nq, hand.nu);
    for (const kin::Finger& f : hand.fingers) S.block(f.joint_offset, f.dof_offset, f.joints(), f.dofs()) = f.S;
    return S * G.inverse();  // q_dh = S σ, q_tree = G σ
  }
};

}  // namespace

TEST(TreeGrasp, SameGraspAsTheDhHand) {
  const Fixture fx;
  const kin::HandModel& hand = *fx.h.dh;
  Eigen::VectorXd sigma = hand.restDofs();
  for (int d = 0; d < hand.nu; ++d) sigma[d] += 0.3 + 0.01 * d;
  sigma = sigma.cwiseMin(Eigen::VectorXd::Constant(hand.nu, 1.2));
  const Eigen::VectorXd q_dh = hand.jointsFromDofs(sigma);
  const Eigen::VectorXd q_tree = kin::treeCoordinatesFromHandJoints(hand, fx.h.tree, q_dh);
  std::vector<ContactSpec> dh_specs;
  std::vector<LinkContactSpec> tree_specs;
  const Eigen::Vector3d offset(0.002, -0.001, 0.003);
  for (const std::string finger : {"thumb", "index", "ring"}) {
    dh_specs.emplace_back(finger, finger == "ring" ? ContactType::SoftFinger : ContactType::HardFinger);
    LinkContactSpec s;
    s.link = finger + "_tip";
    s.type = dh_specs.back().type;
    tree_specs.push_back(s);
  }
  // A contact off the frame's origin, on an intermediate link: its point in the link frame.
  dh_specs.emplace_back("little", ContactType::HardFinger, 3);
  const HandGrasp first = buildHandGrasp(hand, q_dh, dh_specs, std::nullopt);
  const Eigen::Vector3d p_little = first.contacts.back().p_PC + offset;
  dh_specs.back().point_m = p_little;
  const HandGrasp dh = buildHandGrasp(hand, q_dh, dh_specs, std::nullopt);
  // DH link 3 of the little finger (the frame after joint 3) is carried by the tree's link 3.
  LinkContactSpec little;
  little.link = "little_link3";
  kin::TreeData td(fx.urdf);
  kin::treeForwardKinematics(fx.urdf, td, q_tree);
  const kin::Frame& X3 = td.X[static_cast<std::size_t>(fx.urdf.linkIndex("little_link3"))];
  little.point_m = X3.R.transpose() * (p_little - X3.p);
  tree_specs.push_back(little);
  const TreeGrasp tree = buildTreeGrasp(fx.urdf, q_tree, tree_specs, std::nullopt);
  ASSERT_EQ(tree.contacts.size(), dh.contacts.size());
  for (std::size_t i = 0; i < dh.contacts.size(); ++i) EXPECT_TRUE(matricesNear(tree.contacts[i].p_PC, dh.contacts[i].p_PC, 1e-12)) << i;
  EXPECT_TRUE(matricesNear(tree.G, dh.G, 1e-12));
  const Eigen::MatrixXd M = fx.M();
  EXPECT_TRUE(matricesNear(tree.J, dh.J * M, 1e-12));
  // Ω in the tree's coordinates: Mᵀ Ω_dh M (the coupling is linear, so no second-order term).
  const Eigen::VectorXd preload = Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(dh.G.cols()), -1, 1);
  EXPECT_TRUE(matricesNear(treePreloadOmega(fx.urdf, tree, q_tree, preload), M.transpose() * preloadOmega(hand, dh, q_dh, preload) * M, 1e-6));
  // Only the joints that move a contact: thumb 4, index 3, ring 3, and the little's first 3.
  EXPECT_EQ(tree.moving_coordinates.size(), 4u + 3u + 3u + 3u);
}

TEST(TreeGrasp, BadContactsNameTheField) {
  const Fixture fx;
  LinkContactSpec s;
  s.link = "index_nail";
  test::expectInputError([&] { buildTreeGrasp(fx.urdf, Eigen::VectorXd::Zero(fx.urdf.nq), {s}, std::nullopt); }, "contacts[0].link",
                         "unknown link 'index_nail'");
  s.link = "palm";
  test::expectInputError([&] { buildTreeGrasp(fx.urdf, Eigen::VectorXd::Zero(fx.urdf.nq), {s}, std::nullopt); }, "contacts[0].normal",
                         "object centre");
  test::expectInputError([&] { buildTreeGrasp(fx.urdf, Eigen::VectorXd::Zero(3), {s}, std::nullopt); }, "q_joints_rad", "expected 16");
}
