// Fuzz target: hand model YAML (kinematics::parseHandModel, the `--model` of kinematics and grasp),
// then forward kinematics at the rest pose of whatever model was accepted.
#include "bioaware/kinematics/forward_kinematics.hpp"
#include "bioaware/kinematics/hand_model.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("hand_model", [&] {
    const kinematics::HandModel hand = kinematics::parseHandModel(fuzz::text(data, size), "fuzz.yaml");
    fuzz::require(hand.nq >= 0 && hand.nu >= 0, "sizes >= 0");
    for (const auto& f : hand.fingers) {
      fuzz::require(f.joints() <= kinematics::kMaxFingerJoints, "joints <= kMaxFingerJoints");
      fuzz::requireFinite(f.X_PB.matrix(), "X_PB");
      fuzz::requireFinite(f.S, "S");
      fuzz::requireFinite(f.joint_limits_rad, "joint limits");
      fuzz::requireFinite(f.dof_limits_rad, "dof limits");
    }
    kinematics::HandData hd(hand);
    const Eigen::VectorXd q = hand.jointsFromDofs(hand.restDofs());
    kinematics::handForwardKinematics(hand, hd, q);
    for (std::size_t k = 0; k < hand.fingers.size(); ++k) {
      fuzz::requireFinite(hd.fingers[k].tip(hand.fingers[k].joints()).p, "fingertip at rest");
    }
  });
  return 0;
}
