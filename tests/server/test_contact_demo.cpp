// ContactDemo: the detected contact point lies on the patch, near the true one.
#include <gtest/gtest.h>

#include <cmath>

#include "bioaware/server/contact_demo.hpp"

using bioaware::server::ContactDemo;

TEST(ContactDemo, DetectsThePointNearTheTruth) {
  ContactDemo demo(3);
  int found = 0;
  for (int k = 0; k < 200; ++k) {
    const auto j = demo.at(0.05 * k);
    ASSERT_EQ(j["type"], "contact");
    if (!j["contact"].get<bool>()) continue;
    ++found;
    const auto& p = j["point_mm"];
    const auto& c = j["sphere"]["centre_mm"];
    const double r = std::hypot(p[0].get<double>() - c[0].get<double>(), p[1].get<double>() - c[1].get<double>(),
                                p[2].get<double>() - c[2].get<double>());
    EXPECT_NEAR(r, j["sphere"]["radius_mm"].get<double>(), 1e-6);  // on the sphere
    EXPECT_LT(j["error_mm"].get<double>(), 1.0);                    // noise of mN and 0.05 mN m
  }
  EXPECT_GT(found, 190);
}
