// A grasp by a hand model (kinematics module): contacts attached to finger links, their
// Jacobians J̃ from the FK frames, G and J at a configuration, and Ω under a preload.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bioaware/grasp/contact.hpp"
#include "bioaware/kinematics/hand_model.hpp"
#include "bioaware/kinematics/kinematic_tree.hpp"

namespace bioaware::grasp {

/// Where a contact is: a finger, a link of it and optionally a point and normal.
struct ContactSpec {
  ContactSpec() = default;
  explicit ContactSpec(std::string finger_name, ContactType contact_type = ContactType::HardFinger, int link_index = -1)
      : finger(std::move(finger_name)), type(contact_type), link(link_index) {}
  std::string finger;
  ContactType type = ContactType::HardFinger;
  int link = -1;  ///< 1..n: the link after joint `link`; −1: the last link (fingertip)
  std::optional<Eigen::Vector3d> point_m;  ///< palm frame at q; default: the link frame's origin
                                           ///< (for the tip link, the fingertip)
  std::optional<Eigen::Vector3d> normal;   ///< palm frame, into the object; default: towards
                                           ///< the object centre
};

/// The contacts at the reference configuration q̄, each attached to its link.
struct HandGrasp {
  std::vector<Contact> contacts;        ///< palm frame at q̄
  std::vector<int> finger, link;        ///< per contact: finger index, link 1..n
  std::vector<Eigen::Vector3d> p_link;  ///< contact point in its link frame
  Eigen::Vector3d object_center = Eigen::Vector3d::Zero();
  Eigen::MatrixXd G;        ///< 6 × c
  Eigen::MatrixXd J_tilde;  ///< 6k × nq
  Eigen::MatrixXd J;        ///< c × nq
};

/// Builds the grasp at hand joints q (nq). InputError names `field` + "[i]..." for an
/// unknown finger, a link out of range or a zero normal; "q_joints_rad" for a wrong size.
HandGrasp buildHandGrasp(const kinematics::HandModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const std::vector<ContactSpec>& specs, const std::optional<Eigen::Vector3d>& object_center,
                         const std::string& field = "contacts");

/// J̃ (6k × nq) at joints q with the contact points fixed on their links: for a point p on
/// link k, column j ≤ k is [z_{j−1} × (p − o_{j−1}); z_{j−1}] in the palm frame.
Eigen::MatrixXd contactJacobians(const kinematics::HandModel& model, const HandGrasp& grasp,
                                 const Eigen::Ref<const Eigen::VectorXd>& q);
/// Contact points (3 × k, palm frame) at joints q, fixed on their links.
Eigen::MatrixXd contactPoints(const kinematics::HandModel& model, const HandGrasp& grasp,
                              const Eigen::Ref<const Eigen::VectorXd>& q);

/// Ω = ∂(J(q)ᵀ f̄)/∂q at q (nq × nq) for the preload f̄ (c), by central differences of the
/// analytic J (H kept at q̄): the geometric stiffness (2.4) that matters under preload.
Eigen::MatrixXd preloadOmega(const kinematics::HandModel& model, const HandGrasp& grasp,
                             const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& preload);

/// A contact on a link of a kinematic tree (URDF, MJCF): the link by name, the point in that
/// link's frame, the normal in the root frame.
struct LinkContactSpec {
  std::string link;
  ContactType type = ContactType::HardFinger;
  std::optional<Eigen::Vector3d> point_m;  ///< link frame; default: the link frame's origin
  std::optional<Eigen::Vector3d> normal;   ///< root frame, into the object; default: towards the object centre
};

/// The contacts on a tree at its coordinates q̄ (nq): G, J̃ (6k × nq), J (c × nq) in the root frame.
struct TreeGrasp {
  std::vector<Contact> contacts;        ///< root frame at q̄
  std::vector<int> link;                ///< per contact: link index
  std::vector<Eigen::Vector3d> p_link;  ///< contact point in its link frame
  Eigen::Vector3d object_center = Eigen::Vector3d::Zero();
  Eigen::MatrixXd G, J_tilde, J;
  /// The coordinates that move some contact (ancestor joints of the contact links), ascending.
  std::vector<int> moving_coordinates;
};

/// InputError names `field` + "[i].link" for an unknown link, "[i].normal" for a zero normal and
/// "q_joints_rad" for a wrong size or a non-finite value.
TreeGrasp buildTreeGrasp(const kinematics::KinematicTree& tree, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const std::vector<LinkContactSpec>& specs, const std::optional<Eigen::Vector3d>& object_center,
                         const std::string& field = "contacts");
/// J̃ (6k × nq) at coordinates q with the contact points fixed on their links (the tree's point Jacobians).
Eigen::MatrixXd treeContactJacobians(const kinematics::KinematicTree& tree, const TreeGrasp& grasp,
                                     const Eigen::Ref<const Eigen::VectorXd>& q);
/// Ω = ∂(J(q)ᵀ f̄)/∂q (nq × nq), central differences of the analytic J as preloadOmega.
Eigen::MatrixXd treePreloadOmega(const kinematics::KinematicTree& tree, const TreeGrasp& grasp,
                                 const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& preload);

}  // namespace bioaware::grasp
