// VsaReplay: the simulated AwAS run through the combined observer; estimates carry the truth
// of the sample they describe, and the stiffness estimate follows it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bioaware/server/vsa_replay.hpp"

using namespace bioaware::server;

TEST(VsaReplay, EstimatesFollowTheTruth) {
  VsaReplay r(std::string(BIOAWARE_SOURCE_DIR) + "/models/vsa/awas.yaml");
  const int made = r.replaySome(4000);
  EXPECT_GT(made, 3500);  // only the derivative window's warm-up gives no estimate
  std::vector<double> rel;
  ImpedancePoint p, last;
  double t_prev = -1.0;
  while (r.pop(p)) {
    EXPECT_GT(p.t, t_prev);
    t_prev = p.t;
    EXPECT_GT(p.stiffness_true, 0.0);
    EXPECT_GT(p.inertia_true, 0.0);
    if (p.t > 2.0) rel.push_back(std::abs(p.stiffness_est - p.stiffness_true) / p.stiffness_true);
    last = p;
  }
  ASSERT_GT(rel.size(), 1000u);
  std::nth_element(rel.begin(), rel.begin() + rel.size() / 2, rel.end());
  EXPECT_LT(rel[rel.size() / 2], 0.2);  // median relative error after 2 s
  EXPECT_TRUE(std::isfinite(last.inertia_est));
}
