// General kinematic trees (issue 17): named links joined by revolute, prismatic or fixed
// joints with any origin and axis, mimic joints, fixed tendons; the model URDF and MJCF hold.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace bioaware::kinematics {

enum class JointType { Fixed, Revolute, Prismatic };
const char* toString(JointType type);

/// Mass properties of a link, in its own frame (URDF <inertial>, MJCF <inertial>).
struct LinkInertia {
  double mass_kg = 0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();                  ///< centre of mass, link frame
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();          ///< about the centre of mass, link axes
};

/// A capsule on a link (its visual and collision shape on export): the segment from → to in
/// the link frame, swept by a sphere of `radius_m`.
struct LinkCapsule {
  Eigen::Vector3d from_m = Eigen::Vector3d::Zero(), to_m = Eigen::Vector3d::Zero();
  double radius_m = 0;
};

/// A box on a link (the palm): centred at `center_m`, its axes the columns of R, in the link frame.
struct LinkBox {
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_size_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
};

/// The joint between a link and its parent, with URDF's convention: the child link's frame is
/// the joint frame moved by the joint, X_parent_child(q) = X_PJ · M(q), M a rotation by q about
/// `axis` (revolute) or a translation by q along it (prismatic), identity for a fixed joint.
struct TreeJoint {
  std::string name;
  JointType type = JointType::Fixed;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in the parent link's frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         ///< unit, in the joint (= child) frame
  bool limited = false;
  double lower_SI = 0, upper_SI = 0;  ///< rad (revolute) or m (prismatic), of this joint's own value
  /// This joint's value is multiplier · q[coordinate] + offset_SI (URDF mimic, MJCF joint equality);
  /// an independent joint has multiplier 1, offset 0. −1 for a fixed joint.
  int coordinate = -1;
  double multiplier = 1, offset_SI = 0;
  std::string mimic_of;  ///< the master joint's name for a mimic joint, empty otherwise
  double stiffness_SI = 0;  ///< N·m/rad or N/m towards 0 (MJCF joint stiffness; elastic bands)
  double damping_SI = 0;    ///< N·m·s/rad or N·s/m
  bool isMoving() const { return type != JointType::Fixed; }
  bool isMimic() const { return !mimic_of.empty(); }
};

struct TreeLink {
  std::string name;
  int parent = -1;  ///< parent link index; −1 for the root (link 0)
  TreeJoint joint;  ///< from the parent (unused for the root)
  LinkInertia inertia;
  std::vector<LinkCapsule> capsules;
  std::vector<LinkBox> boxes;
};

/// A fixed tendon: its length is Σ coefficient_i · (value of joint i) (MJCF <fixed>; the
/// adaptive synergy R of (2.19) for the SoftHand). Joints are link indices.
struct FixedTendon {
  std::string name;
  std::vector<int> links;             ///< links whose (moving) joint the tendon crosses
  std::vector<double> coefficients;   ///< m per rad (or per m), one per entry of `links`
};

/// The whole tree. Built once (buildTree, the importers, treeFromHand) and never changed.
/// Links are in topological order: every parent index is smaller than its child's.
struct KinematicTree {
  std::string name;
  std::vector<TreeLink> links;
  /// The independent joint coordinates q (nq): coordinate_links[i] is the link whose joint is
  /// coordinate i's master. Mimic joints follow them and are not coordinates.
  std::vector<int> coordinate_links;
  int nq = 0;
  /// Optional coupling (synergy) q = S σ (nq × m, (1.20)); empty: σ = q.
  Eigen::MatrixXd S;
  std::vector<FixedTendon> tendons;

  /// Link index of `link_name`; InputError(field, ...) listing a few names otherwise.
  int linkIndex(const std::string& link_name, const std::string& field = "link") const;
  /// −1 when absent.
  int findLink(const std::string& link_name) const;
  /// The independent joints' names, in the order of q.
  std::vector<std::string> jointNames() const;
  /// nq × 2 limits of the coordinates (their master joints'; ±inf when unlimited).
  Eigen::MatrixX2d coordinateLimits() const;
  /// Actuated inputs σ: S.cols(), or nq without a coupling.
  int inputs() const { return S.size() == 0 ? nq : static_cast<int>(S.cols()); }
  /// q from σ (nq): S σ, or σ itself.
  Eigen::VectorXd jointsFromInputs(const Eigen::Ref<const Eigen::VectorXd>& sigma) const;
  /// Row vector (1 × nq) of a tendon's length per coordinate: Σ coefficient · multiplier.
  Eigen::RowVectorXd tendonMatrixRow(const FixedTendon& tendon) const;
};

/// Checks a tree assembled by hand or by an importer and fills the coordinates: names unique
/// and non-empty, parents before children, unit (non-zero) axes, lower ≤ upper, mimic masters
/// existing, moving and acyclic (mimic chains are resolved to the final master), tendon links
/// moving. The order of coordinates is the links' order of their master joints. Throws
/// InputError(`source` + ": " + the joint or link named) otherwise.
void finalizeTree(KinematicTree& tree, const std::string& source);

}  // namespace bioaware::kinematics
