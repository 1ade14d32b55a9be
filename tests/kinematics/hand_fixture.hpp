// THE First Hand model loaded once for the kinematics tests, and random configurations.
#pragma once

#include <random>

#include "bioaware/kinematics/hand_model.hpp"

namespace bioaware::test {

inline const kinematics::HandModel& theFirstHand() {
  static const kinematics::HandModel model =
      kinematics::loadHandModel(std::string(BIOAWARE_SOURCE_DIR) + "/models/hands/the_first_hand.yaml");
  return model;
}

/// σ uniform in the finger's DoF limits.
inline Eigen::VectorXd randomDofs(const kinematics::Finger& f, std::mt19937& rng) {
  Eigen::VectorXd s(f.dofs());
  for (int c = 0; c < f.dofs(); ++c) {
    std::uniform_real_distribution<double> u(f.dof_limits_rad(c, 0), f.dof_limits_rad(c, 1));
    s[c] = u(rng);
  }
  return s;
}

}  // namespace bioaware::test
