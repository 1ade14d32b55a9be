// DH hands as kinematic trees (mimic joints from S), their capsules, palm and masses.
#include "bioaware/kinematics/hand_tree.hpp"

#include <algorithm>
#include <cmath>

#include "bioaware/core/error.hpp"
#include "bioaware/core/yaml.hpp"

namespace bioaware::kinematics {
namespace {

/// The fixed part of a DH row, Rz(θ_off) Tz(d) Tx(a) Rx(α) (tables 1.1–1.5).
Eigen::Isometry3d dhFixed(const DhRow& r) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.rotate(Eigen::AngleAxisd(r.theta_offset_rad, Eigen::Vector3d::UnitZ()));
  X.translate(Eigen::Vector3d(0, 0, r.d_m));
  X.translate(Eigen::Vector3d(r.a_m, 0, 0));
  X.rotate(Eigen::AngleAxisd(r.alpha_rad, Eigen::Vector3d::UnitX()));
  return X;
}

/// Whether every joint of every finger is driven by exactly one DoF (S has one non-zero per row).
bool mimicRepresentable(const HandModel& hand) {
  for (const Finger& f : hand.fingers) {
    for (int j = 0; j < f.joints(); ++j) {
      int nonzero = 0;
      for (int d = 0; d < f.dofs(); ++d) nonzero += f.S(j, d) != 0.0;
      if (nonzero != 1) return false;
    }
    for (int d = 0; d < f.dofs(); ++d) {
      if (f.S.col(d).isZero(0)) return false;
    }
  }
  return true;
}

Eigen::Matrix3d skewSquared(const Eigen::Vector3d& d) { return d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose(); }

}  // namespace

HandGeometry loadHandGeometry(const std::string& path, const std::string& key) {
  const yaml::Field root = yaml::loadFile(path);
  HandGeometry g;
  g.density_kg_per_m3 = root["density_kg_per_m3"].asPositive();
  const yaml::Field entry = root.has(key) ? root[key] : root["default"];
  g.link_radius_m = entry["link_radius_mm"].asPositive() * 1e-3;
  const yaml::Field palm = entry["palm"];
  g.palm.center_m = palm["center_mm"].asVector(3) * 1e-3;
  g.palm.half_size_m = palm["half_size_mm"].asVector(3) * 1e-3;
  for (int k = 0; k < 3; ++k) {
    if (!(g.palm.half_size_m[k] > 0)) {
      throw InputError(palm["half_size_mm"][static_cast<std::size_t>(k)].path, "must be positive");
    }
  }
  return g;
}

KinematicTree treeFromHand(const HandModel& hand, const HandGeometry& geometry) {
  KinematicTree tree;
  tree.name = hand.name;
  TreeLink palm;
  palm.name = "palm";
  tree.links.push_back(palm);
  const bool mimic = mimicRepresentable(hand);
  std::vector<Eigen::MatrixXd> blocks;
  for (const Finger& f : hand.fingers) {
    int parent = 0;
    Eigen::Isometry3d origin = f.X_PB;
    std::vector<std::string> master(static_cast<std::size_t>(f.dofs()));
    std::vector<double> master_gain(static_cast<std::size_t>(f.dofs()), 0.0);
    for (int i = 0; i < f.joints(); ++i) {
      TreeLink l;
      l.name = f.name + "_link" + std::to_string(i + 1);
      l.parent = parent;
      TreeJoint& j = l.joint;
      j.name = f.name + "_j" + std::to_string(i + 1);
      j.type = JointType::Revolute;
      j.X_PJ = origin;
      j.axis = Eigen::Vector3d::UnitZ();
      j.limited = true;
      j.lower_SI = f.joint_limits_rad(i, 0);
      j.upper_SI = f.joint_limits_rad(i, 1);
      if (mimic) {
        int d = 0;
        while (f.S(i, d) == 0.0) ++d;
        const double s = f.S(i, d);
        const auto du = static_cast<std::size_t>(d);
        if (master[du].empty()) {
          master[du] = j.name;
          master_gain[du] = s;
          // The coordinate is this joint's own angle s σ_d: both boxes bound it.
          const double a = s * f.dof_limits_rad(d, 0), b = s * f.dof_limits_rad(d, 1);
          j.lower_SI = std::max(j.lower_SI, std::min(a, b));
          j.upper_SI = std::min(j.upper_SI, std::max(a, b));
        } else {
          j.mimic_of = master[du];
          j.multiplier = s / master_gain[du];
          j.offset_SI = 0;
        }
      }
      tree.links.push_back(l);
      parent = static_cast<int>(tree.links.size()) - 1;
      origin = dhFixed(f.dh[static_cast<std::size_t>(i)]);
    }
    TreeLink tip;
    tip.name = f.name + "_tip";
    tip.parent = parent;
    tip.joint.name = f.name + "_tip_joint";
    tip.joint.type = JointType::Fixed;
    tip.joint.X_PJ = origin;
    tree.links.push_back(tip);
    blocks.push_back(f.S);
  }
  if (!mimic) {
    // Every DH joint is a coordinate; the coupling is the block-diagonal S of the fingers.
    tree.S = Eigen::MatrixXd::Zero(hand.nq, hand.nu);
    for (std::size_t k = 0; k < hand.fingers.size(); ++k) {
      const Finger& f = hand.fingers[k];
      tree.S.block(f.joint_offset, f.dof_offset, f.joints(), f.dofs()) = blocks[k];
    }
  }
  addLinkGeometry(tree, geometry);
  finalizeTree(tree, hand.name);
  return tree;
}

Eigen::VectorXd treeCoordinatesFromHandJoints(const HandModel& hand, const KinematicTree& tree,
                                              const Eigen::Ref<const Eigen::VectorXd>& q_hand) {
  if (q_hand.size() != hand.nq) {
    throw InputError("q_joints", "expected " + std::to_string(hand.nq) + " joint angles, got " + std::to_string(q_hand.size()));
  }
  Eigen::VectorXd q(tree.nq);
  for (int c = 0; c < tree.nq; ++c) {
    const std::string& name = tree.links[static_cast<std::size_t>(tree.coordinate_links[static_cast<std::size_t>(c)])].joint.name;
    // "<finger>_j<i>": the finger's joint i (from 1).
    const auto sep = name.rfind("_j");
    const std::string finger = name.substr(0, sep);
    const int i = std::stoi(name.substr(sep + 2)) - 1;
    q[c] = q_hand[hand.fingers[static_cast<std::size_t>(hand.fingerIndex(finger))].joint_offset + i];
  }
  return q;
}

LinkInertia capsuleInertia(const LinkCapsule& c, double rho) {
  const Eigen::Vector3d d = c.to_m - c.from_m;
  const double h = d.norm(), r = c.radius_m;
  const double m_cyl = rho * M_PI * r * r * h, m_hemi = rho * 2.0 / 3.0 * M_PI * r * r * r;
  const double axial = m_cyl * r * r / 2 + 2 * m_hemi * 2.0 / 5.0 * r * r;
  // Each hemisphere: 83/320 m r² about its own centre of mass, which is 3r/8 beyond the cap's base.
  const double arm = h / 2 + 3.0 * r / 8;
  const double perp = m_cyl * (h * h / 12 + r * r / 4) + 2 * (m_hemi * 83.0 / 320.0 * r * r + m_hemi * arm * arm);
  const Eigen::Vector3d u = h > 1e-12 ? Eigen::Vector3d(d / h) : Eigen::Vector3d::UnitZ();
  LinkInertia out;
  out.mass_kg = m_cyl + 2 * m_hemi;
  out.com_m = 0.5 * (c.from_m + c.to_m);
  out.inertia_kg_m2 = perp * (Eigen::Matrix3d::Identity() - u * u.transpose()) + axial * u * u.transpose();
  return out;
}

LinkInertia boxInertia(const LinkBox& b, double rho) {
  const Eigen::Vector3d s = 2 * b.half_size_m;
  LinkInertia out;
  out.mass_kg = rho * s.prod();
  out.com_m = b.center_m;
  const Eigen::Matrix3d I_box = (out.mass_kg / 12.0) *
                                Eigen::Vector3d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                                                s.x() * s.x() + s.y() * s.y())
                                    .asDiagonal();
  out.inertia_kg_m2 = b.R * I_box * b.R.transpose();
  return out;
}

LinkInertia combineInertia(const LinkInertia& a, const LinkInertia& b) {
  LinkInertia out;
  out.mass_kg = a.mass_kg + b.mass_kg;
  if (!(out.mass_kg > 0)) return out;
  out.com_m = (a.mass_kg * a.com_m + b.mass_kg * b.com_m) / out.mass_kg;
  out.inertia_kg_m2 = a.inertia_kg_m2 + a.mass_kg * skewSquared(a.com_m - out.com_m) + b.inertia_kg_m2 +
                      b.mass_kg * skewSquared(b.com_m - out.com_m);
  return out;
}

void addLinkGeometry(KinematicTree& tree, const HandGeometry& g) {
  for (std::size_t i = 1; i < tree.links.size(); ++i) {
    TreeLink& l = tree.links[i];
    if (!l.capsules.empty() || !l.joint.isMoving()) continue;
    for (std::size_t k = i + 1; k < tree.links.size(); ++k) {
      if (tree.links[k].parent != static_cast<int>(i)) continue;
      const Eigen::Vector3d to = tree.links[k].joint.X_PJ.translation();
      if (to.norm() > 1e-9) l.capsules.push_back({Eigen::Vector3d::Zero(), to, g.link_radius_m});
    }
    // A joint module with no length of its own (the SoftHand's abduction, between two joints
    // at one point) is a knuckle: a sphere of the link radius, so that it has a mass.
    if (l.capsules.empty()) l.capsules.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), g.link_radius_m});
  }
  TreeLink& root = tree.links[0];
  if (root.capsules.empty() && root.boxes.empty()) root.boxes.push_back(g.palm);
  for (TreeLink& l : tree.links) {
    if (l.inertia.mass_kg > 0) continue;
    for (const LinkCapsule& c : l.capsules) l.inertia = combineInertia(l.inertia, capsuleInertia(c, g.density_kg_per_m3));
    for (const LinkBox& b : l.boxes) l.inertia = combineInertia(l.inertia, boxInertia(b, g.density_kg_per_m3));
  }
}

}  // namespace bioaware::kinematics
