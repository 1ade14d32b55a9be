// Shared by the tree, URDF and MJCF tests: the YAML hands as DH models and trees, random
// coordinates within limits, and frame comparisons.
#pragma once

#include <map>
#include <random>

#include "bioaware/kinematics/hand_file.hpp"
#include "bioaware/kinematics/tree_kinematics.hpp"
#include "test_util.hpp"

namespace bioaware::test {

inline std::string handPath(const std::string& stem) {
  return std::string(BIOAWARE_SOURCE_DIR) + "/models/hands/" + stem + ".yaml";
}

inline const kinematics::HandFile& yamlHand(const std::string& stem) {
  static std::map<std::string, kinematics::HandFile> cache;
  auto it = cache.find(stem);
  if (it == cache.end()) it = cache.emplace(stem, kinematics::loadHandFile(handPath(stem))).first;
  return it->second;
}

/// Coordinates uniform within their limits (±π where unlimited).
inline Eigen::VectorXd randomCoordinates(const kinematics::KinematicTree& tree, std::mt19937& rng) {
  const Eigen::MatrixX2d L = tree.coordinateLimits();
  Eigen::VectorXd q(tree.nq);
  for (int c = 0; c < tree.nq; ++c) {
    const double lo = std::isfinite(L(c, 0)) ? L(c, 0) : -M_PI, hi = std::isfinite(L(c, 1)) ? L(c, 1) : M_PI;
    q[c] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

/// Largest difference of position (m) and rotation entries between two trees' link poses,
/// matched by link name, at the same coordinates.
inline double linkPoseDifference(const kinematics::KinematicTree& a, const kinematics::KinematicTree& b,
                                 const Eigen::VectorXd& q) {
  kinematics::TreeData da(a), db(b);
  kinematics::treeForwardKinematics(a, da, q);
  kinematics::treeForwardKinematics(b, db, q);
  double worst = 0;
  for (std::size_t i = 0; i < a.links.size(); ++i) {
    const int j = b.findLink(a.links[i].name);
    if (j < 0) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, (da.X[i].p - db.X[static_cast<std::size_t>(j)].p).cwiseAbs().maxCoeff());
    worst = std::max(worst, (da.X[i].R - db.X[static_cast<std::size_t>(j)].R).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace bioaware::test
