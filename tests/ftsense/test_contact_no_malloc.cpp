// The contact solvers allocate nothing: they can run in a 1 kHz loop. Counted by the
// malloc interposer of tests/alloc_count.cpp (Eigen's own check is compiled out in Release).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "alloc_count.hpp"
#include "bioaware/ftsense/contact.hpp"

using namespace bioaware::ftsense;

TEST(ContactNoMalloc, ClosedFormsIterativeAndPads) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  Ellipsoid e;
  e.A = Eigen::Vector3d(1.0, 10.0 / 12, 0.5).asDiagonal();
  e.R = 0.01;
  Pad pad;
  pad.model = PadModel::Quadratic;
  pad.thickness_m = 0.002;
  pad.stiffness_N_per_m = 3000.0;
  pad.stiffness_N_per_m2 = 1e6;
  const Surface surfaces[] = {Surface{e}, Surface{Sphere{0.02}}, Surface{Cylinder{0.01, Eigen::Vector3d::UnitZ()}},
                              Surface{Plane{Eigen::Vector3d::UnitZ(), 0.02}},
                              Surface{Superquadric{Eigen::Vector3d(0.01, 0.012, 0.02), 0.7, 0.8}},
                              Surface{Sphere{0.02}, Eigen::Vector3d(0, 0, 0.001), Eigen::Matrix3d::Identity(), pad}};
  const SensorWrench w{Eigen::Vector3d(1, 0.5, -5), Eigen::Vector3d(-0.01, 0.02, 0.002)};
  ContactOptions options;
  options.friction_coefficient = 0.5;
  int contacts = 0;
  const long allocations = bioaware::test::countAllocations([&] {
    for (const auto& s : surfaces) {
      const ContactSurface compiled(s);
      contacts += contact(compiled, w, options).contact() ? 1 : 0;
      contacts += contact(s, w, options).contact() ? 1 : 0;
      contacts += contactByIteration(s, w, options).contact() ? 1 : 0;
    }
  });
  EXPECT_EQ(allocations, 0);
  EXPECT_GE(contacts, 15);
}
