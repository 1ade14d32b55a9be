// The real-time steps (controllers, depth estimator, safety supervisor) allocate nothing:
// counted by the malloc interposer of tests/alloc_count.cpp (sees new and Eigen alike).
#include <gtest/gtest.h>

#include <numbers>

#include "alloc_count.hpp"
#include "bioaware/softness/fyd2_control.hpp"
#include "bioaware/softness/fyd2_safety.hpp"

namespace bioaware::softness {
namespace {

TEST(RealTime, ControllerAndSafetyStepsDoNotAllocate) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  const Fyd2Model m = defaultFyd2Model();
  ThesisStiffnessController a(m, m.sigma_ref_N_per_m, 0.01);
  ThesisFaController b(m, m.xi_specimen1_N_per_m4, 0.01);
  ImprovedStiffnessController c(m, m.sigma_ref_N_per_m, 1e-3);
  ImprovedFaController d(m, m.xi_specimen1_N_per_m4, 1e-3);
  SafetySupervisor s(m);
  Fyd2Reading r;
  r.stretch_measured_rad = 30.0 * std::numbers::pi / 180.0;
  double sink = 0.0;
  const long allocations = bioaware::test::countAllocations([&] {
    for (int k = 0; k < 2000; ++k) {
      r.t_s = k * 1e-3;
      r.force_fresh = true;
      r.force_N = 0.002 * k;
      r.frame_ready = k % 33 == 0;
      r.area_m2 = 1e-6 * k / 10.0;
      r.frame_capture_t_s = r.t_s - 0.1;
      sink += a.step(r) + b.step(r) + c.step(r) + d.step(r);
      sink += s.filter(sink, r, 1e-3);
    }
  });
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(sink, 0.0);
}

}  // namespace
}  // namespace bioaware::softness
