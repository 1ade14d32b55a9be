// VsaReplay: the simulated AwAS run through the combined observer; estimates carry the truth
// of the sample they describe, and the stiffness estimate follows it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bioaware/runtime/vsa_replay.hpp"

using namespace bioaware::runtime;

TEST(VsaReplay, EstimatesFollowTheTruth) {
  VsaReplay r(std::string(BIOAWARE_SOURCE_DIR) + "/models/vsa/awas.yaml");
  const int made = r.replaySome(4000);
  EXPECT_GT(made, 3500);  // only the derivative window's warm-up gives no estimate
  std::vector<double> rel;
  ImpedancePoint p, last;
  double t_prev = -1.0;
  while (r.pop(p)) {
    EXPECT_GT(p.t_s, t_prev);
    t_prev = p.t_s;
    EXPECT_GT(p.stiffness_true_Nm_per_rad, 0.0);
    EXPECT_GT(p.inertia_true_kgm2, 0.0);
    if (p.t_s > 2.0) rel.push_back(std::abs(p.stiffness_est_Nm_per_rad - p.stiffness_true_Nm_per_rad) / p.stiffness_true_Nm_per_rad);
    last = p;
  }
  ASSERT_GT(rel.size(), 1000u);
  std::nth_element(rel.begin(), rel.begin() + rel.size() / 2, rel.end());
  EXPECT_LT(rel[rel.size() / 2], 0.2);  // median relative error after 2 s
  EXPECT_TRUE(std::isfinite(last.inertia_est_kgm2));
}

// Each point carries the sample fed to the observer (the bridge's JointState): its time is at
// or after the estimate's (which describes a sample `lag` back), its angles and torques finite.
TEST(VsaReplay, PointsCarryTheSampleFed) {
  VsaReplay r(std::string(BIOAWARE_SOURCE_DIR) + "/models/vsa/awas.yaml");
  ASSERT_GT(r.replaySome(500), 0);
  ImpedancePoint p;
  double fed_prev = -1.0;
  int points = 0;
  while (r.pop(p)) {
    ++points;
    EXPECT_GE(p.sample_t_s, p.t_s);
    EXPECT_GT(p.sample_t_s, fed_prev);
    fed_prev = p.sample_t_s;
    for (double v : {p.q_rad, p.theta1_rad, p.theta2_rad, p.tau_spring_Nm, p.tau1_Nm, p.tau2_Nm})
      EXPECT_TRUE(std::isfinite(v));
  }
  EXPECT_GT(points, 0);
}
