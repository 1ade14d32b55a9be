// The contact solvers allocate nothing: they can run in a 1 kHz loop. Counted by the
// malloc interposer of tests/alloc_count.cpp (Eigen's own check is compiled out in Release).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "alloc_count.hpp"
#include "bioaware/ftsense/contact.hpp"

using namespace bioaware::ftsense;

TEST(ContactNoMalloc, ClosedFormsAndIterative) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  Ellipsoid e;
  e.A = Eigen::Vector3d(1.0, 10.0 / 12, 0.5).asDiagonal();
  e.R_m = 0.01;
  const Surface surfaces[] = {{e, {}}, {Sphere{0.02}, {}}, {Cylinder{0.01, Eigen::Vector3d::UnitZ()}, {}},
                              {Plane{Eigen::Vector3d::UnitZ(), 0.02}, {}},
                              {Superquadric{Eigen::Vector3d(0.01, 0.012, 0.02), 0.7, 0.8}, {}}};
  Wrench w;
  w.f = Eigen::Vector3d(1, 0.5, -5);
  w.m = Eigen::Vector3d(-0.01, 0.02, 0.002);
  int contacts = 0;
  const long allocations = bioaware::test::countAllocations([&] {
    for (const auto& s : surfaces) {
      contacts += detectContact(s, w).contact() ? 1 : 0;
      contacts += detectContactIterative(s, w).contact() ? 1 : 0;
    }
  });
  EXPECT_EQ(allocations, 0);
  EXPECT_GE(contacts, 8);
}
