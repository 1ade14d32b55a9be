// The allocation counter sees allocations (so a zero count elsewhere means something).
#include "alloc_count.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

TEST(AllocCount, SeesEigenAndNewAndNothingElse) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  EXPECT_GE(bioaware::test::countAllocations([] {
              Eigen::VectorXd v(100);
              v.setZero();
              EXPECT_EQ(v.sum(), 0.0);
            }), 1);
  EXPECT_GE(bioaware::test::countAllocations([] {
              std::vector<int> v(1000, 1);
              volatile int* sink = v.data();
              (void)sink;
            }), 1);
  EXPECT_EQ(bioaware::test::countAllocations([] {
              Eigen::Vector3d a(1, 2, 3);
              volatile double s = a.norm();
              (void)s;
            }), 0);
}

TEST(AllocCount, CountingWithoutTheRequirementFailsInTheSanitizerTree) {
  // The other half of "a zero count means something": where the counter is compiled out, a
  // count taken without BIOAWARE_REQUIRE_ALLOC_COUNT() is a failure, not a vacuous pass.
  if (bioaware::test::kAllocationCounting) GTEST_SKIP() << "the sanitizer tree's check; counting works here";
  EXPECT_NONFATAL_FAILURE(bioaware::test::countAllocations([] {}), "BIOAWARE_REQUIRE_ALLOC_COUNT");
}
