// Forward kinematics and point Jacobians of kinematic trees, allocation-free after TreeData.
#include "bioaware/kinematics/tree_kinematics.hpp"

#include "bioaware/core/error.hpp"

namespace bioaware::kinematics {

TreeData::TreeData(const KinematicTree& tree)
    : X(tree.links.size()), value(tree.links.size(), 0.0), axis(tree.links.size(), Eigen::Vector3d::Zero()) {}

void treeForwardKinematics(const KinematicTree& tree, TreeData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  eigen_assert(q.size() == tree.nq);
  data.X[0] = Frame{};
  for (std::size_t i = 1; i < tree.links.size(); ++i) {
    const TreeLink& l = tree.links[i];
    const TreeJoint& j = l.joint;
    const Frame& P = data.X[static_cast<std::size_t>(l.parent)];
    Frame& C = data.X[i];
    // The joint frame X_0J = X_0P · X_PJ; the child is it moved by the joint.
    const Eigen::Matrix3d R_J = P.R * j.X_PJ.linear();
    const Eigen::Vector3d p_J = P.p + P.R * j.X_PJ.translation();
    const double v = j.coordinate >= 0 ? j.multiplier * q[j.coordinate] + j.offset_SI : 0.0;
    data.value[i] = v;
    data.axis[i] = R_J * j.axis;
    switch (j.type) {
      case JointType::Revolute:
        C.R = R_J * Eigen::AngleAxisd(v, j.axis).toRotationMatrix();
        C.p = p_J;
        break;
      case JointType::Prismatic:
        C.R = R_J;
        C.p = p_J + data.axis[i] * v;
        break;
      case JointType::Fixed:
        C.R = R_J;
        C.p = p_J;
        break;
    }
  }
}

void treeForwardKinematicsChecked(const KinematicTree& tree, TreeData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const std::string& field) {
  if (q.size() != tree.nq) {
    throw InputError(field, "expected " + std::to_string(tree.nq) + " joint values (" + tree.name + "), got " +
                                std::to_string(q.size()));
  }
  if (!q.allFinite()) throw InputError(field, "must be finite");
  treeForwardKinematics(tree, data, q);
}

Eigen::Vector3d treePoint(const TreeData& data, int link, const Eigen::Vector3d& p_L) {
  const Frame& X = data.X[static_cast<std::size_t>(link)];
  return X.p + X.R * p_L;
}

namespace {

/// Adds every ancestor joint's column of the point's Jacobian: rows 0-2 linear, 3-5 angular
/// (when `angular`); the shared walk of treeJacobian and treePositionJacobian.
template <class Matrix>
void accumulate(const KinematicTree& tree, const TreeData& data, int link, const Eigen::Vector3d& p, Matrix& J, bool angular) {
  for (int l = link; l > 0; l = tree.links[static_cast<std::size_t>(l)].parent) {
    const TreeJoint& j = tree.links[static_cast<std::size_t>(l)].joint;
    if (j.coordinate < 0) continue;
    const Eigen::Vector3d& a = data.axis[static_cast<std::size_t>(l)];
    if (j.type == JointType::Revolute) {
      // (1.10): [a × (p − o); a], the axis through the joint frame's origin (the child's).
      J.template block<3, 1>(0, j.coordinate) += j.multiplier * a.cross(p - data.X[static_cast<std::size_t>(l)].p);
      if (angular) J.template block<3, 1>(3, j.coordinate) += j.multiplier * a;
    } else {
      J.template block<3, 1>(0, j.coordinate) += j.multiplier * a;
    }
  }
}

}  // namespace

void treeJacobian(const KinematicTree& tree, const TreeData& data, int link, const Eigen::Vector3d& p_L,
                  Eigen::Ref<Eigen::MatrixXd> J) {
  eigen_assert(J.rows() == 6 && J.cols() == tree.nq);
  J.setZero();
  accumulate(tree, data, link, treePoint(data, link, p_L), J, true);
}

void treePositionJacobian(const KinematicTree& tree, const TreeData& data, int link, const Eigen::Vector3d& p_L,
                          Eigen::Ref<Eigen::MatrixXd> Jp) {
  eigen_assert(Jp.rows() == 3 && Jp.cols() == tree.nq);
  Jp.setZero();
  accumulate(tree, data, link, treePoint(data, link, p_L), Jp, false);
}

bool isAncestor(const KinematicTree& tree, int ancestor, int link) {
  for (int l = link; l >= 0; l = tree.links[static_cast<std::size_t>(l)].parent) {
    if (l == ancestor) return true;
  }
  return false;
}

}  // namespace bioaware::kinematics
