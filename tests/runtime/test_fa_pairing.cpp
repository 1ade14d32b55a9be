// F(A) pairs: a frame's area goes with the force recorded at its exposure tick (not at its
// delivery), only within the force range and the kept history.
#include <gtest/gtest.h>

#include "bioaware/runtime/fa_pairing.hpp"

namespace bioaware::runtime {
namespace {

TEST(FaPairing, TheForceAtExposure) {
  const double dt = 1e-3;
  FaPairing p(dt, 0.5, 4.5);
  DeviceReading r;
  double area = 0.0, force = 0.0;
  for (int k = 1; k <= 300; ++k) {
    r.t_s = k * dt;
    r.force_N = 0.01 * k;  // 1 N at 100 ms, 2 N at 200 ms
    r.frame = false;
    if (k == 200) r.frame = true, r.area_m2 = 1e-4, r.frame_capture_t_s = 0.1;  // exposed 100 ms earlier
    const bool paired = p.update(r, area, force);
    EXPECT_EQ(paired, k == 200) << k;
  }
  EXPECT_DOUBLE_EQ(area, 1e-4);
  EXPECT_DOUBLE_EQ(force, 1.0);  // not the 2 N of delivery
}

TEST(FaPairing, OutsideTheRangeOrTheHistoryNoPair) {
  const double dt = 1e-3;
  FaPairing p(dt, 0.5, 4.5);
  DeviceReading r;
  double area = 0.0, force = 0.0;
  r.t_s = 0.01, r.force_N = 0.2;
  EXPECT_FALSE(p.update(r, area, force));
  r.t_s = 0.02, r.frame = true, r.area_m2 = 1e-4, r.frame_capture_t_s = 0.01;
  EXPECT_FALSE(p.update(r, area, force));  // 0.2 N: below the range
  r.t_s = 5.0, r.frame_capture_t_s = 0.02;
  EXPECT_FALSE(p.update(r, area, force));  // beyond the history
  r.frame_capture_t_s = 6.0;
  EXPECT_FALSE(p.update(r, area, force));  // exposed in the future
  r.area_m2 = 0.0, r.frame_capture_t_s = 4.99;
  EXPECT_FALSE(p.update(r, area, force));  // no contact found
}

}  // namespace
}  // namespace bioaware::runtime
