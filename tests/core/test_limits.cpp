// The wording of a refused request: the quantity, its value and the owner's limits.
#include "bioaware/core/limits.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace bioaware;

TEST(Limits, RefusalsNameTheValueAndTheRange) {
  EXPECT_EQ(beyondLimits("stiffness", 1.5, {0.0203, 1.2}, "N/mm", "the device"),
            "stiffness 1.5 N/mm beyond the device's 0.0203\xE2\x80\x93" "1.2 N/mm");
  EXPECT_EQ(beyondLimits("crown position", 99, {0, 30}, "mm", "the FYD crown"),
            "crown position 99 mm beyond the FYD crown's 0\xE2\x80\x93" "30 mm");
  EXPECT_EQ(beyondLimits("count", std::nan(""), {1, 100}, "", "the loop"), "count nan beyond the loop's 1\xE2\x80\x93" "100");
  const Limits l{0.0459, 0.2034};
  EXPECT_TRUE(l.contains(0.118));
  EXPECT_TRUE(l.contains(0.0459));
  EXPECT_FALSE(l.contains(0.5));
  EXPECT_FALSE(l.contains(std::nan("")));
  EXPECT_DOUBLE_EQ(l.clamp(0.5), 0.2034);
  EXPECT_DOUBLE_EQ(l.clamp(-1), 0.0459);
  EXPECT_DOUBLE_EQ(l.clamp(0.1), 0.1);
}
