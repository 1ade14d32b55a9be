// Private to the library (not installed): a hand read from an already parsed file, for a
// loader whose file holds the hand and blocks of its own (the SoftHand's, grasp/softhand.cpp).
#pragma once

#include "bioaware/core/yaml.hpp"
#include "bioaware/kinematics/hand_model.hpp"

namespace bioaware::kinematics {

/// Reads the hand of `root` without judging the file's other keys; the caller refuses the
/// keys neither it nor this read (yaml::readWhole), as loadHandModel does for a hand alone.
HandModel readHandModel(const yaml::Field& root);

}  // namespace bioaware::kinematics
