// Fuzz target: URDF text (kinematics::parseUrdf, the `--model X.urdf` of kinematics and grasp),
// then FK at zero and the written URDF read back with the same coordinates.
#include "bioaware/kinematics/tree_kinematics.hpp"
#include "bioaware/kinematics/urdf.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("urdf", [&] {
    const kinematics::KinematicTree tree = kinematics::parseUrdf(fuzz::text(data, size), "fuzz.urdf");
    fuzz::require(tree.nq >= 0 && !tree.links.empty(), "a root and nq >= 0");
    kinematics::TreeData d(tree);
    kinematics::treeForwardKinematics(tree, d, Eigen::VectorXd::Zero(tree.nq));
    const kinematics::KinematicTree back = kinematics::parseUrdf(kinematics::writeUrdf(tree), "written.urdf");
    fuzz::require(back.nq == tree.nq && back.links.size() == tree.links.size(), "the written URDF reads back");
  });
  return 0;
}
