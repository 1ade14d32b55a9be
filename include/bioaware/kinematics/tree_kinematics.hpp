// Forward kinematics and geometric Jacobians of a KinematicTree: every link's pose in the root
// frame, and the Jacobian (1.10) of any point on any link w.r.t. the independent joints.
#pragma once

#include <vector>

#include "bioaware/kinematics/forward_kinematics.hpp"
#include "bioaware/kinematics/kinematic_tree.hpp"

namespace bioaware::kinematics {

/// Workspace and results for one tree, allocated once (Pinocchio's Data for its Model).
struct TreeData {
  explicit TreeData(const KinematicTree& tree);
  std::vector<Frame> X;       ///< X_0L: each link's pose in the root frame
  std::vector<double> value;  ///< each link's joint value (rad or m; 0 for fixed and root)
  std::vector<Eigen::Vector3d> axis;  ///< each link's joint axis in the root frame
};

/// Link poses at independent joints q (nq). Allocates nothing; q's size is checked by an assert
/// only (use treeForwardKinematicsChecked at a boundary).
void treeForwardKinematics(const KinematicTree& tree, TreeData& data, const Eigen::Ref<const Eigen::VectorXd>& q);
/// The same, throwing InputError(field, ...) for a wrong size or a non-finite entry.
void treeForwardKinematicsChecked(const KinematicTree& tree, TreeData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const std::string& field);

/// After treeForwardKinematics: J (6 × nq, linear rows then angular, root frame) of the point
/// p_L (link frame) on `link`: column c sums multiplier · [a × (p − o); a] (revolute) or
/// multiplier · [a; 0] (prismatic) over the link's ancestor joints driven by coordinate c.
/// J must be 6 × nq already. Allocates nothing.
void treeJacobian(const KinematicTree& tree, const TreeData& data, int link, const Eigen::Vector3d& p_L,
                  Eigen::Ref<Eigen::MatrixXd> J);
/// Only the linear rows (3 × nq).
void treePositionJacobian(const KinematicTree& tree, const TreeData& data, int link, const Eigen::Vector3d& p_L,
                          Eigen::Ref<Eigen::MatrixXd> Jp);

/// The point p_L (link frame) of `link` in the root frame, after treeForwardKinematics.
Eigen::Vector3d treePoint(const TreeData& data, int link, const Eigen::Vector3d& p_L);

/// Whether `ancestor` is `link` or on its path to the root.
bool isAncestor(const KinematicTree& tree, int ancestor, int link);

}  // namespace bioaware::kinematics
