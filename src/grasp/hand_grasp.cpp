// Contacts on the links of a hand model: J̃ from the FK frames, G, J and Ω.
#include "bioaware/grasp/hand_grasp.hpp"

#include "bioaware/core/error.hpp"
#include "bioaware/kinematics/forward_kinematics.hpp"
#include "bioaware/kinematics/tree_kinematics.hpp"

namespace bioaware::grasp {

namespace kin = bioaware::kinematics;

namespace {

void checkJoints(const kin::HandModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (q.size() != model.nq) {
    throw InputError("q_joints_rad", "expected " + std::to_string(model.nq) + " joint angles (" + model.name +
                                         "), got " + std::to_string(q.size()));
  }
  if (!q.allFinite()) throw InputError("q_joints_rad", "must be finite");
}

/// FK of one finger at the hand joint vector q.
kin::FingerData fingerAt(const kin::Finger& finger, const Eigen::Ref<const Eigen::VectorXd>& q) {
  kin::FingerData data(finger);
  kin::fingerForwardKinematics(finger, data, q.segment(finger.joint_offset, finger.joints()));
  return data;
}

}  // namespace

HandGrasp buildHandGrasp(const kin::HandModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const std::vector<ContactSpec>& specs, const std::optional<Eigen::Vector3d>& center,
                         const std::string& field) {
  checkJoints(model, q);
  if (specs.empty()) throw InputError(field, "at least one contact is needed");
  HandGrasp g;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const ContactSpec& s = specs[i];
    const std::string at = field + "[" + std::to_string(i) + "]";
    int fi = 0;
    try {
      fi = model.fingerIndex(s.finger);
    } catch (const InputError& e) {
      throw InputError(at + ".finger", e.what());
    }
    const kin::Finger& finger = model.fingers[static_cast<std::size_t>(fi)];
    const int link = s.link < 0 ? finger.joints() : s.link;
    if (link < 1 || link > finger.joints()) {
      throw InputError(at + ".link", "must be in 1.." + std::to_string(finger.joints()) + " for " + finger.name +
                                         ", got " + std::to_string(s.link));
    }
    const kin::FingerData data = fingerAt(finger, q);
    const kin::Frame& X = data.frames[static_cast<std::size_t>(link)];
    Contact c;
    c.type = s.type;
    c.p_PC = s.point_m ? *s.point_m : X.p;
    g.contacts.push_back(c);
    g.finger.push_back(fi);
    g.link.push_back(link);
    g.p_link.push_back(X.R.transpose() * (c.p_PC - X.p));
  }
  g.object_center = center ? *center : contactCentroid(g.contacts);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    Eigen::Vector3d n = specs[i].normal ? *specs[i].normal : Eigen::Vector3d(g.object_center - g.contacts[i].p_PC);
    if (!(n.norm() > 1e-12)) {
      throw InputError(at + ".normal", specs[i].normal ? "must be non-zero"
                                                       : "the contact point is the object centre; give a normal");
    }
    g.contacts[i].normal = n.normalized();
  }
  g.G = graspMatrix(g.contacts, g.object_center);
  g.J_tilde = contactJacobians(model, g, q);
  g.J = handJacobian(g.contacts, g.J_tilde);
  return g;
}

Eigen::MatrixXd contactPoints(const kin::HandModel& model, const HandGrasp& g, const Eigen::Ref<const Eigen::VectorXd>& q) {
  checkJoints(model, q);
  Eigen::MatrixXd P(3, static_cast<Eigen::Index>(g.contacts.size()));
  for (std::size_t i = 0; i < g.contacts.size(); ++i) {
    const kin::Finger& finger = model.fingers[static_cast<std::size_t>(g.finger[i])];
    const kin::FingerData data = fingerAt(finger, q);
    const kin::Frame& X = data.frames[static_cast<std::size_t>(g.link[i])];
    P.col(static_cast<Eigen::Index>(i)) = X.p + X.R * g.p_link[i];
  }
  return P;
}

Eigen::MatrixXd contactJacobians(const kin::HandModel& model, const HandGrasp& g, const Eigen::Ref<const Eigen::VectorXd>& q) {
  checkJoints(model, q);
  Eigen::MatrixXd Jt = Eigen::MatrixXd::Zero(6 * static_cast<Eigen::Index>(g.contacts.size()), model.nq);
  for (std::size_t i = 0; i < g.contacts.size(); ++i) {
    const kin::Finger& finger = model.fingers[static_cast<std::size_t>(g.finger[i])];
    const kin::FingerData data = fingerAt(finger, q);
    const kin::Frame& X = data.frames[static_cast<std::size_t>(g.link[i])];
    const Eigen::Vector3d p = X.p + X.R * g.p_link[i];
    for (int j = 0; j < g.link[i]; ++j) {
      // DH joint j+1 turns about z of frame j, through its origin.
      const kin::Frame& F = data.frames[static_cast<std::size_t>(j)];
      const Eigen::Vector3d z = F.R.col(2);
      const Eigen::Index col = finger.joint_offset + j;
      Jt.block<3, 1>(6 * static_cast<Eigen::Index>(i), col) = z.cross(p - F.p);
      Jt.block<3, 1>(6 * static_cast<Eigen::Index>(i) + 3, col) = z;
    }
  }
  return Jt;
}

Eigen::MatrixXd preloadOmega(const kin::HandModel& model, const HandGrasp& g, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& preload) {
  checkJoints(model, q);
  const Eigen::MatrixXd H = selectionMatrix(g.contacts);
  if (preload.size() != H.rows()) {
    throw InputError("preload_N", "expected " + std::to_string(H.rows()) + " contact force components, got " +
                                      std::to_string(preload.size()));
  }
  const Eigen::VectorXd Hf = H.transpose() * preload;
  Eigen::MatrixXd Omega(model.nq, model.nq);
  const double h = 1e-6;
  Eigen::VectorXd qp = q, qm = q;
  for (int k = 0; k < model.nq; ++k) {
    qp(k) = q(k) + h;
    qm(k) = q(k) - h;
    Omega.col(k) = (contactJacobians(model, g, qp).transpose() * Hf - contactJacobians(model, g, qm).transpose() * Hf) / (2 * h);
    qp(k) = qm(k) = q(k);
  }
  return Omega;
}

TreeGrasp buildTreeGrasp(const kin::KinematicTree& tree, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const std::vector<LinkContactSpec>& specs, const std::optional<Eigen::Vector3d>& center,
                         const std::string& field) {
  kin::TreeData data(tree);
  kin::treeForwardKinematicsChecked(tree, data, q, "q_joints_rad");
  if (specs.empty()) throw InputError(field, "at least one contact is needed");
  TreeGrasp g;
  std::vector<bool> moving(static_cast<std::size_t>(tree.nq), false);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const LinkContactSpec& s = specs[i];
    const std::string at = field + "[" + std::to_string(i) + "]";
    const int link = tree.linkIndex(s.link, at + ".link");
    const Eigen::Vector3d p_L = s.point_m ? *s.point_m : Eigen::Vector3d::Zero();
    Contact c;
    c.type = s.type;
    c.p_PC = kin::treePoint(data, link, p_L);
    g.contacts.push_back(c);
    g.link.push_back(link);
    g.p_link.push_back(p_L);
    for (int l = link; l > 0; l = tree.links[static_cast<std::size_t>(l)].parent) {
      const int coordinate = tree.links[static_cast<std::size_t>(l)].joint.coordinate;
      if (coordinate >= 0) moving[static_cast<std::size_t>(coordinate)] = true;
    }
  }
  for (int k = 0; k < tree.nq; ++k) {
    if (moving[static_cast<std::size_t>(k)]) g.moving_coordinates.push_back(k);
  }
  g.object_center = center ? *center : contactCentroid(g.contacts);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    const Eigen::Vector3d n = specs[i].normal ? *specs[i].normal : Eigen::Vector3d(g.object_center - g.contacts[i].p_PC);
    if (!(n.norm() > 1e-12)) {
      throw InputError(at + ".normal", specs[i].normal ? "must be non-zero" : "the contact point is the object centre; give a normal");
    }
    g.contacts[i].normal = n.normalized();
  }
  g.G = graspMatrix(g.contacts, g.object_center);
  g.J_tilde = treeContactJacobians(tree, g, q);
  g.J = handJacobian(g.contacts, g.J_tilde);
  return g;
}

Eigen::MatrixXd treeContactJacobians(const kin::KinematicTree& tree, const TreeGrasp& g, const Eigen::Ref<const Eigen::VectorXd>& q) {
  kin::TreeData data(tree);
  kin::treeForwardKinematicsChecked(tree, data, q, "q_joints_rad");
  Eigen::MatrixXd Jt(6 * static_cast<Eigen::Index>(g.contacts.size()), tree.nq);
  Eigen::MatrixXd J(6, tree.nq);
  for (std::size_t i = 0; i < g.contacts.size(); ++i) {
    kin::treeJacobian(tree, data, g.link[i], g.p_link[i], J);
    Jt.middleRows(6 * static_cast<Eigen::Index>(i), 6) = J;
  }
  return Jt;
}

Eigen::MatrixXd treePreloadOmega(const kin::KinematicTree& tree, const TreeGrasp& g, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& preload) {
  const Eigen::MatrixXd H = selectionMatrix(g.contacts);
  if (preload.size() != H.rows()) {
    throw InputError("preload_N", "expected " + std::to_string(H.rows()) + " contact force components, got " + std::to_string(preload.size()));
  }
  const Eigen::VectorXd Hf = H.transpose() * preload;
  Eigen::MatrixXd Omega(tree.nq, tree.nq);
  const double h = 1e-6;
  Eigen::VectorXd qp = q, qm = q;
  for (int k = 0; k < tree.nq; ++k) {
    qp(k) = q(k) + h;
    qm(k) = q(k) - h;
    Omega.col(k) = (treeContactJacobians(tree, g, qp).transpose() * Hf - treeContactJacobians(tree, g, qm).transpose() * Hf) / (2 * h);
    qp(k) = qm(k) = q(k);
  }
  return Omega;
}

}  // namespace bioaware::grasp
