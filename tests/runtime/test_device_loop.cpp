// DeviceLoop without its thread: the limits come from the model, commands beyond them are
// refused by the loop, stop always works, a press produces force and F(A) pairs, ticks do
// not allocate.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "alloc_count.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/runtime/device_loop.hpp"
#include "bioaware/runtime/fyd2_device.hpp"
#include "bioaware/softness/fyd2_model.hpp"
#include "loop_commands.hpp"

using namespace bioaware::runtime;
using bioaware::softness::defaultFyd2Model;

namespace {

using bioaware::runtime::test::cmd;
using bioaware::runtime::test::run;

}  // namespace

TEST(DeviceLimits, FromTheCharacterization) {
  const auto m = defaultFyd2Model();
  const DeviceLimits l = deviceLimits(m);
  // sigma = 2 lambda delta (5.1) at the ends of the characterized range.
  EXPECT_NEAR(l.sigma_min_N_per_m, 2.0 * m.lambda.y.front() * m.stiffness_eval_min_depth_m, 1e-9);
  EXPECT_NEAR(l.sigma_max_N_per_m, 2.0 * m.lambda.y.back() * m.stiffness_eval_min_depth_m, 1e-9);
  // The thesis's 1 N/mm and the silicone specimens are inside; the table 4.1 specimens too.
  EXPECT_LE(l.sigma_min_N_per_m, 67.0);
  EXPECT_GE(l.sigma_max_N_per_m, m.sigma_ref_N_per_m);
  EXPECT_LT(l.xi_min_N_per_m4, m.xi_specimen2_N_per_m4);
  EXPECT_GT(l.xi_max_N_per_m4, m.xi_specimen1_N_per_m4);
}

TEST(DeviceLimits, ByThetaTheXiRangeFollowsTable51sCf) {
  auto m = defaultFyd2Model();
  const DeviceLimits flat = deviceLimits(m);
  m.area_correction_source = bioaware::softness::AreaCorrectionSource::ByTheta;
  const DeviceLimits l = deviceLimits(m);
  // xi = lambda delta^2 / (C.F. A_mo)^2 at table 5.1's own angles (10..80 deg, C.F. typed from
  // the thesis), at whole-mm depths of a press: all inside the range the loop accepts.
  const double cf[8] = {1.5, 2, 1.5, 2.6, 3.2, 5, 6, 4.8};
  double lo = 1e300, hi = 0.0;
  for (int i = 0; i < 8; ++i)
    for (int d_mm = 1; d_mm <= 25; ++d_mm) {
      const double d = d_mm * 1e-3, a = cf[i] * bioaware::softness::modelContactArea(d, m.finger_radius_m, m.half_length_m);
      const double xi = m.lambda.y[i] * d * d / (a * a);
      lo = std::min(lo, xi), hi = std::max(hi, xi);
    }
  EXPECT_LE(l.xi_min_N_per_m4, lo * (1 + 1e-12));
  EXPECT_GE(l.xi_max_N_per_m4, hi * (1 - 1e-12));
  EXPECT_NEAR(l.xi_max_N_per_m4, hi, 0.05 * hi);  // the maximum sits at a node (80 deg, C.F. 4.8)
  // The largest C.F. is 6 and the smallest 1.5 where the constant is 3.325: the range moves.
  EXPECT_NE(l.xi_min_N_per_m4, flat.xi_min_N_per_m4);
  EXPECT_DOUBLE_EQ(l.sigma_max_N_per_m, flat.sigma_max_N_per_m);  // stiffness knows no area
}

TEST(DeviceLoop, RefusesBeyondTheLimitsAndStopAlwaysWorks) {
  DeviceLoop loop(defaultFyd2Model(), {});
  const DeviceLimits& l = loop.limits();
  EXPECT_FALSE(run(loop, cmd(Command::Type::Configure, l.sigma_max_N_per_m * 1.01)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::Configure, -1.0)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::Configure, NAN)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::Configure, l.xi_max_N_per_m4 * 2.0, ControlMode::Fa)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::Manual, l.stretch_max_rad + 0.01)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::Press, 1.0)).accepted);  // not running
  EXPECT_TRUE(run(loop, cmd(Command::Type::Start)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::Press, l.force_max_N + 0.1)).accepted);
  Command many = cmd(Command::Type::Press, 1.0);
  many.count = 101;
  EXPECT_FALSE(run(loop, many).accepted);
  EXPECT_TRUE(run(loop, cmd(Command::Type::Configure, 118.0)).accepted);
  EXPECT_TRUE(run(loop, cmd(Command::Type::Stop)).accepted);
  EXPECT_TRUE(run(loop, cmd(Command::Type::Stop)).accepted);  // idempotent
  Sample s;
  while (loop.popRecord(s)) {
  }
  EXPECT_EQ(LoopState(s.state), LoopState::Idle);
  EXPECT_DOUBLE_EQ(s.reference_SI, 118.0);  // refused commands changed nothing
}

TEST(DeviceLoop, APressMakesForceAndPairsAndStopWithdraws) {
  DeviceLoop loop(defaultFyd2Model(), {});
  run(loop, cmd(Command::Type::Configure, 5.0e7, ControlMode::Fa));
  run(loop, cmd(Command::Type::Start));
  EXPECT_TRUE(run(loop, cmd(Command::Type::Press, 3.0)).accepted);
  double fmax = 0.0;
  int pairs = 0;
  Sample s;
  for (int k = 0; k < 2500; ++k) {
    loop.tickOnce(1e-3);
    while (loop.popRecord(s)) {
      fmax = std::max(fmax, s.force_N);
      pairs += s.pair;
      if (s.pair) {
        EXPECT_GE(s.pair_force_N, loop.model().fa_force_lo_N);
        EXPECT_GT(s.pair_area_m2, 0.0);
      }
    }
  }
  EXPECT_GT(fmax, 2.5);
  EXPECT_LT(fmax, 4.0);
  EXPECT_GT(pairs, 5);
  // Stop mid-press: the finger goes back above the fabric, the force to zero.
  run(loop, cmd(Command::Type::Press, 3.0));
  for (int k = 0; k < 600; ++k) loop.tickOnce(1e-3);
  run(loop, cmd(Command::Type::Stop));
  for (int k = 0; k < 1500; ++k) loop.tickOnce(1e-3);
  while (loop.popRecord(s)) {
  }
  EXPECT_LT(s.finger_depth_m, 0.0);
  EXPECT_NEAR(s.force_N, 0.0, 0.05);
  EXPECT_EQ(LoopState(s.state), LoopState::Idle);
}

TEST(DeviceLoop, TicksDoNotAllocate) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  DeviceLoop loop(defaultFyd2Model(), {});
  run(loop, cmd(Command::Type::Start));
  run(loop, cmd(Command::Type::Press, 3.0));
  for (int k = 0; k < 100; ++k) loop.tickOnce(1e-3);
  const long n = bioaware::test::countAllocations([&] {
    loop.submit(cmd(Command::Type::Configure, 200.0));
    for (int k = 0; k < 500; ++k) loop.tickOnce(1e-3);
  });
  EXPECT_EQ(n, 0);
}

TEST(DeviceLoop, AStopRequestEndsTheThreadWithTheDeviceHalted) {
  // SIGINT/SIGTERM raise the process-wide flag (core/stop.hpp): the loop's own thread halts
  // the device and ends within a period, whatever the transport thread does.
  DeviceLoop loop(defaultFyd2Model(), {});
  loop.startThread();
  ASSERT_TRUE(loop.submit(cmd(Command::Type::Start)));
  Sample s;
  bool ran = false;
  for (int k = 0; k < 20000 && !ran; ++k) {  // 20 s at most, a few ms when unloaded
    while (loop.popRecord(s)) ran = ran || s.state == int(LoopState::Running);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(ran);
  bioaware::requestStop();
  bool ended = false;
  for (int k = 0; k < 20000 && !ended; ++k) {
    ended = !loop.running();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  bioaware::clearStopRequest();
  loop.stopThread();
  EXPECT_TRUE(ended);
}
