// A DH hand (HandModel, the YAML hands) as a KinematicTree: the palm is the root, each finger a
// chain `<finger>_j<i>` with a frame link `<finger>_tip`, couplings of S as mimic joints.
#pragma once

#include <string>

#include "bioaware/kinematics/hand_model.hpp"
#include "bioaware/kinematics/kinematic_tree.hpp"

namespace bioaware::kinematics {

/// Shapes and masses a DH hand is given as a tree (models/hands/hand_geometry.yaml): capsules
/// along the phalanges, a box for the palm, masses from a density.
struct HandGeometry {
  double link_radius_m = 0.009;
  double density_kg_per_m3 = 1040;
  LinkBox palm;  ///< in the palm frame
};

/// The geometry of hand `key` (a model file's stem, e.g. "the_first_hand") from a
/// hand_geometry.yaml; the file's `default` entry when the key is absent. InputError names the field.
HandGeometry loadHandGeometry(const std::string& path, const std::string& key);

/// The tree of a DH hand. Links: `palm` (root), `<finger>_link<i>` (moved by joint i, i from 1
/// in DH order) and `<finger>_tip` (the DH frame after the last row, on a fixed joint); joints
/// `<finger>_j<i>` and `<finger>_tip_joint`. Link i's frame is DH frame i−1 turned by q_i, so
/// the next joint's origin is the fixed part Rz(θ_off) Tz(d) Tx(a) Rx(α) of row i.
/// The coupling S becomes mimic joints when each joint is driven by one DoF: the first joint
/// of a DoF's column is its master (coordinate = that joint's own angle, S_jd σ_d), the others
/// mimic it with multiplier S_id / S_jd. Otherwise every DH joint is a coordinate and the tree
/// carries S. Limits: a master's joint limits intersected with S_jd times its DoF limits.
KinematicTree treeFromHand(const HandModel& hand, const HandGeometry& geometry = {});

/// The tree's coordinates from the hand's DH joint vector (nq): each master's own angle.
Eigen::VectorXd treeCoordinatesFromHandJoints(const HandModel& hand, const KinematicTree& tree,
                                              const Eigen::Ref<const Eigen::VectorXd>& q_hand);

/// Adds capsules along every moving link's spine (from its origin to each child joint's origin)
/// and masses from the density; the root gets `geometry.palm` if the tree has no shape there.
void addLinkGeometry(KinematicTree& tree, const HandGeometry& geometry);

/// Capsule mass properties (solid cylinder and two hemispheres of density ρ) in the link frame.
LinkInertia capsuleInertia(const LinkCapsule& capsule, double density_kg_per_m3);
/// Box mass properties.
LinkInertia boxInertia(const LinkBox& box, double density_kg_per_m3);
/// Sum of mass properties (parallel-axis theorem), in the same frame.
LinkInertia combineInertia(const LinkInertia& a, const LinkInertia& b);

}  // namespace bioaware::kinematics
