// DeviceLoop without its thread: the limits come from the model, commands beyond them are
// refused by the loop, stop always works, a press produces force and F(A) pairs, ticks do
// not allocate.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "alloc_count.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/server/device_loop.hpp"
#include "bioaware/softness/fyd2_model.hpp"
#include "loop_commands.hpp"

using namespace bioaware::server;
using bioaware::softness::defaultFyd2Model;

namespace {

using bioaware::server::test::cmd;
using bioaware::server::test::run;

}  // namespace

TEST(DeviceLimits, FromTheCharacterization) {
  const auto m = defaultFyd2Model();
  const DeviceLimits l = deviceLimits(m);
  // sigma = 2 lambda delta (5.1) at the ends of the characterized range.
  EXPECT_NEAR(l.sigma_min, 2.0 * m.lambda.y.front() * m.stiffness_eval_min_depth, 1e-9);
  EXPECT_NEAR(l.sigma_max, 2.0 * m.lambda.y.back() * m.stiffness_eval_min_depth, 1e-9);
  // The thesis's 1 N/mm and the silicone specimens are inside; the table 4.1 specimens too.
  EXPECT_LE(l.sigma_min, 67.0);
  EXPECT_GE(l.sigma_max, m.sigma_ref);
  EXPECT_LT(l.xi_min, m.xi_specimen2);
  EXPECT_GT(l.xi_max, m.xi_specimen1);
}

TEST(DeviceLoop, RefusesBeyondTheLimitsAndStopAlwaysWorks) {
  DeviceLoop loop(defaultFyd2Model(), {});
  const DeviceLimits& l = loop.limits();
  EXPECT_FALSE(run(loop, cmd(Command::Type::configure, l.sigma_max * 1.01)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::configure, -1.0)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::configure, NAN)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::configure, l.xi_max * 2.0, ControlMode::fa)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::manual, l.stretch_max + 0.01)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::press, 1.0)).accepted);  // not running
  EXPECT_TRUE(run(loop, cmd(Command::Type::start)).accepted);
  EXPECT_FALSE(run(loop, cmd(Command::Type::press, l.force_max + 0.1)).accepted);
  Command many = cmd(Command::Type::press, 1.0);
  many.count = 101;
  EXPECT_FALSE(run(loop, many).accepted);
  EXPECT_TRUE(run(loop, cmd(Command::Type::configure, 118.0)).accepted);
  EXPECT_TRUE(run(loop, cmd(Command::Type::stop)).accepted);
  EXPECT_TRUE(run(loop, cmd(Command::Type::stop)).accepted);  // idempotent
  Sample s;
  while (loop.popRecord(s)) {
  }
  EXPECT_EQ(LoopState(s.state), LoopState::idle);
  EXPECT_DOUBLE_EQ(s.reference, 118.0);  // refused commands changed nothing
}

TEST(DeviceLoop, APressMakesForceAndPairsAndStopWithdraws) {
  DeviceLoop loop(defaultFyd2Model(), {});
  run(loop, cmd(Command::Type::configure, 5.0e7, ControlMode::fa));
  run(loop, cmd(Command::Type::start));
  EXPECT_TRUE(run(loop, cmd(Command::Type::press, 3.0)).accepted);
  double fmax = 0.0;
  int pairs = 0;
  Sample s;
  for (int k = 0; k < 2500; ++k) {
    loop.tickOnce(1e-3);
    while (loop.popRecord(s)) {
      fmax = std::max(fmax, s.force);
      pairs += s.pair;
      if (s.pair) {
        EXPECT_GE(s.pair_force, loop.model().fa_force_lo);
        EXPECT_GT(s.pair_area, 0.0);
      }
    }
  }
  EXPECT_GT(fmax, 2.5);
  EXPECT_LT(fmax, 4.0);
  EXPECT_GT(pairs, 5);
  // Stop mid-press: the finger goes back above the fabric, the force to zero.
  run(loop, cmd(Command::Type::press, 3.0));
  for (int k = 0; k < 600; ++k) loop.tickOnce(1e-3);
  run(loop, cmd(Command::Type::stop));
  for (int k = 0; k < 1500; ++k) loop.tickOnce(1e-3);
  while (loop.popRecord(s)) {
  }
  EXPECT_LT(s.finger_depth, 0.0);
  EXPECT_NEAR(s.force, 0.0, 0.05);
  EXPECT_EQ(LoopState(s.state), LoopState::idle);
}

TEST(DeviceLoop, TicksDoNotAllocate) {
  DeviceLoop loop(defaultFyd2Model(), {});
  run(loop, cmd(Command::Type::start));
  run(loop, cmd(Command::Type::press, 3.0));
  for (int k = 0; k < 100; ++k) loop.tickOnce(1e-3);
  const long n = bioaware::test::countAllocations([&] {
    loop.submit(cmd(Command::Type::configure, 200.0));
    for (int k = 0; k < 500; ++k) loop.tickOnce(1e-3);
  });
  EXPECT_EQ(n, 0);
}

TEST(DeviceLoop, AStopRequestHaltsTheDeviceAtTheNextTick) {
  // SIGINT/SIGTERM raise the process-wide flag (core/stop.hpp): the loop's own thread stops
  // the motion at its next tick, whatever the server thread does.
  DeviceLoop loop(defaultFyd2Model(), {});
  loop.startThread();
  ASSERT_TRUE(loop.submit(cmd(Command::Type::start)));
  Sample s;
  const auto until = [&](int state) {
    for (int k = 0; k < 20000; ++k) {  // 20 s at most, a few ms when unloaded
      while (loop.popRecord(s)) if (s.state == state) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  };
  ASSERT_TRUE(until(int(LoopState::running)));
  bioaware::requestStop();
  const bool halted = until(int(LoopState::idle));
  bioaware::clearStopRequest();
  loop.stopThread();
  EXPECT_TRUE(halted);
}
