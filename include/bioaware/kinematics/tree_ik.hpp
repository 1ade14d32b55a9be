// Position IK of a point on any link of a kinematic tree: damped least squares on the joints
// that move it (1.12) with the joint limits as an active set, restarts when a start stalls.
#pragma once

#include "bioaware/kinematics/inverse_kinematics.hpp"
#include "bioaware/kinematics/tree_kinematics.hpp"

namespace bioaware::kinematics {

struct TreeIkResult {
  IkStatus status = IkStatus::MaxIterations;
  Eigen::VectorXd q;           ///< nq: the coordinates that move the link solved, the others kept
  Eigen::Vector3d position_m;  ///< the point reached, root frame
  double residual_m = 0;
  int iterations = 0;
  int starts = 0;
  std::vector<double> error_history_m;
};

/// Moves the point p_L (frame of `link`) to `target_m` (root frame) from q_start (nq), within
/// the coordinates' limits (mimic joints follow their masters; a coupling S is not applied: the
/// tree's coordinates are the unknowns). Uses options.tolerance_m, max_iterations, restarts,
/// dls_* and record_history; the method is always damped least squares. Never throws on an
/// unreachable target (Unreachable, the closest point); InputError for a wrong q_start size.
TreeIkResult solveTreeIk(const KinematicTree& tree, TreeData& data, int link, const Eigen::Vector3d& p_L,
                         const Eigen::Vector3d& target_m, const Eigen::Ref<const Eigen::VectorXd>& q_start,
                         const IkOptions& options = {});

}  // namespace bioaware::kinematics
