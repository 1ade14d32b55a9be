// The finger-press profile against its phases written out: a press at the model's speed to the
// force, the hold, the release to 2 mm above, the pause; counts; a withdraw releases at once.
#include <gtest/gtest.h>

#include <cmath>

#include "bioaware/runtime/finger_press.hpp"

namespace bioaware::runtime {
namespace {

softness::FingerSpec spec() {
  softness::FingerSpec s;
  s.speed_m_per_s = 0.01, s.max_force_N = 4.0, s.max_depth_m = 5e-3, s.hold_s = 0.1, s.pause_s = 0.2;
  return s;
}

TEST(FingerPress, PhasesInOrderWithTheirDurations) {
  const double dt = 1e-3;
  FingerPress f(spec());
  EXPECT_EQ(f.phase(), FingerPress::Phase::Rest);
  EXPECT_DOUBLE_EQ(f.step(0.0, dt), FingerPress::kRestDepth_m);  // at rest nothing moves
  f.press(1.0, 2, 0.0);
  f.step(0.0, dt);  // the pause ends at once (no delay)
  EXPECT_EQ(f.phase(), FingerPress::Phase::Press);
  EXPECT_EQ(f.started(), 1);
  // A force proportional to the depth below the fabric, k = 400 N/m: 1 N at 2.5 mm.
  const auto force = [](double depth) { return std::max(0.0, depth) * 400.0; };
  int ticks = 0;
  while (f.phase() == FingerPress::Phase::Press) f.step(force(f.depth_m()), dt), ++ticks;
  // From -2 mm to 2.5 mm at 10 mm/s: 0.45 s (the tick that sees 1 N switches to hold).
  EXPECT_NEAR(ticks * dt, 0.45, 2 * dt);
  EXPECT_EQ(f.phase(), FingerPress::Phase::Hold);
  ticks = 0;
  while (f.phase() == FingerPress::Phase::Hold) f.step(force(f.depth_m()), dt), ++ticks;
  EXPECT_NEAR(ticks * dt, 0.1, 2 * dt);
  while (f.phase() == FingerPress::Phase::Release) f.step(0.0, dt);
  EXPECT_LE(f.depth_m(), FingerPress::kRestDepth_m);
  EXPECT_EQ(f.completed(), 1);
  EXPECT_EQ(f.phase(), FingerPress::Phase::Pause);  // a second press is due
  ticks = 0;
  while (f.phase() == FingerPress::Phase::Pause) f.step(0.0, dt), ++ticks;
  EXPECT_NEAR(ticks * dt, 0.2, 2 * dt);
  EXPECT_EQ(f.started(), 2);
  while (f.phase() != FingerPress::Phase::Rest) f.step(force(f.depth_m()), dt);
  EXPECT_EQ(f.completed(), 2);
}

TEST(FingerPress, DepthLimitDelayAndWithdraw) {
  const double dt = 1e-3;
  FingerPress f(spec());
  f.press(100.0, FingerPress::kForever, 0.05);  // a force never reached; the first press 50 ms late
  int ticks = 0;
  while (f.phase() != FingerPress::Phase::Press) f.step(0.0, dt), ++ticks;
  EXPECT_NEAR(ticks * dt, 0.05, 2 * dt);
  while (f.phase() == FingerPress::Phase::Press) f.step(0.0, dt);
  EXPECT_NEAR(f.depth_m(), 5e-3, 0.011 * dt);  // stopped by the depth limit
  f.withdraw();
  EXPECT_EQ(f.phase(), FingerPress::Phase::Release);
  while (f.phase() == FingerPress::Phase::Release) f.step(0.0, dt);
  EXPECT_EQ(f.phase(), FingerPress::Phase::Rest);  // no press after a withdraw, even "forever"
}

}  // namespace
}  // namespace bioaware::runtime
