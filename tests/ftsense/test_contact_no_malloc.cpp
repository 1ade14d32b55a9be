// The contact solvers allocate nothing (EIGEN_RUNTIME_NO_MALLOC): they can run in a 1 kHz loop.
#define EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "bioaware/ftsense/contact.hpp"

using namespace bioaware::ftsense;

TEST(ContactNoMalloc, ClosedFormsAndIterative) {
  Ellipsoid e;
  e.A = Eigen::Vector3d(1.0, 10.0 / 12, 0.5).asDiagonal();
  e.R = 0.01;
  const Surface surfaces[] = {{e, {}}, {Sphere{0.02}, {}}, {Cylinder{0.01, Eigen::Vector3d::UnitZ()}, {}},
                              {Plane{Eigen::Vector3d::UnitZ(), 0.02}, {}},
                              {Superquadric{Eigen::Vector3d(0.01, 0.012, 0.02), 0.7, 0.8}, {}}};
  Wrench w;
  w.f = Eigen::Vector3d(1, 0.5, -5);
  w.m = Eigen::Vector3d(-0.01, 0.02, 0.002);
  int contacts = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  for (const auto& s : surfaces) {
    contacts += detectContact(s, w).contact() ? 1 : 0;
    contacts += detectContactIterative(s, w).contact() ? 1 : 0;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_GE(contacts, 8);
}
