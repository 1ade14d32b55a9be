// SpscRing: order, capacity, and a producer/consumer pair on two threads losing nothing.
#include <gtest/gtest.h>

#include <thread>

#include "bioaware/runtime/spsc_ring.hpp"

using bioaware::runtime::SpscRing;

TEST(SpscRing, FifoAndCapacity) {
  SpscRing<int, 8> q;
  EXPECT_EQ(q.capacity(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_TRUE(q.push(i));
  EXPECT_FALSE(q.push(99));  // full
  EXPECT_EQ(q.size(), 7u);
  int v = -1;
  for (int i = 0; i < 7; ++i) {
    ASSERT_TRUE(q.pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(q.pop(v));
  for (int round = 0; round < 20; ++round) {  // wrap-around
    EXPECT_TRUE(q.push(round));
    ASSERT_TRUE(q.pop(v));
    EXPECT_EQ(v, round);
  }
}

TEST(SpscRing, TwoThreadsEverythingInOrder) {
  SpscRing<long, 64> q;
  constexpr long n = 50000;
  std::thread producer([&] {
    for (long i = 0; i < n;)
      if (q.push(i)) ++i;
  });
  long expected = 0, v = 0;
  while (expected < n)
    if (q.pop(v)) {
      ASSERT_EQ(v, expected);
      ++expected;
    }
  producer.join();
  EXPECT_FALSE(q.pop(v));
}
