// SampleHistory: the newest sample not after a time, the oldest beyond the ring, wrap-around.
#include "bioaware/softness/sample_history.hpp"

#include <gtest/gtest.h>

using bioaware::softness::SampleHistory;

TEST(SampleHistory, TheNewestSampleNotAfterTheTime) {
  SampleHistory<8> h;
  EXPECT_TRUE(h.empty());
  for (int k = 0; k < 5; ++k) h.push(0.1 * k, 10.0 * k);  // t = 0, 0.1, ..., 0.4
  EXPECT_FALSE(h.empty());
  EXPECT_DOUBLE_EQ(h.at(0.25), 20.0);  // t = 0.2
  EXPECT_DOUBLE_EQ(h.at(0.4), 40.0);
  EXPECT_DOUBLE_EQ(h.at(9.0), 40.0);   // the future: the newest
  EXPECT_DOUBLE_EQ(h.at(-1.0), 0.0);   // before the first: the oldest
}

TEST(SampleHistory, KeepsTheLastNAcrossTheWrap) {
  SampleHistory<4> h;
  for (int k = 0; k < 10; ++k) h.push(k, k);  // keeps t = 6..9
  EXPECT_DOUBLE_EQ(h.at(7.5), 7.0);
  EXPECT_DOUBLE_EQ(h.at(2.0), 6.0);  // older than the ring: its oldest
}
