// A kinematic tree and its poses as JSON (the CLI's describe/fk, the report's and dashboard's
// views of the hands): names, joints, limits, mimics, tendons; link poses in the root frame.
#pragma once

#include "bioaware/core/json.hpp"
#include "bioaware/kinematics/tree_kinematics.hpp"

namespace bioaware::kinematics {

/// {"name","joint_names","inputs","links":[{"name","parent","joint","type","origin":[[4×4]],
/// "axis","limits"([lo,hi], null ends when unlimited),"mimic":{"joint","multiplier","offset"}|null,
/// "stiffness","damping"}],"synergy":[[nq×m]]|null,"tendons":[{"name","coefficients":{joint: c},
/// "R_per_coordinate":[nq]}]}.
Json treeDescriptionJson(const KinematicTree& tree);
/// {"<link>": {"position_m":[3],"rotation":[[3×3]]}, …} for every link, after FK.
Json linkPosesJson(const KinematicTree& tree, const TreeData& data);
/// {"<joint>": value} for every moving joint (mimic joints included), after FK.
Json jointValuesJson(const KinematicTree& tree, const TreeData& data);
/// Every capsule and box of the tree with its link ({"capsules":[{"link","from_m","to_m","radius_m"}],
/// "boxes":[{"link","center_m","half_size_m","rotation"}]}): what a viewer draws from the poses.
Json treeShapesJson(const KinematicTree& tree);

}  // namespace bioaware::kinematics
