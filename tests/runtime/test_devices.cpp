// The devices a runtime loop drives besides the simulated FYD-2: the simulated FYD (crown to
// the table 4.1 position, F = k/(2 pi R) A, F(A) refused) and the FYD-2 motor board over a pty
// (targets at +-theta_s, load cell, faults latched without hanging, motors stopped on halt).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <thread>

#include "alloc_count.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/devices/fyd2_board_sim.hpp"
#include "bioaware/runtime/device_loop.hpp"
#include "bioaware/runtime/fyd2_device.hpp"
#include "bioaware/runtime/fyd_device.hpp"
#include "bioaware/softness/fyd.hpp"
#include "bioaware/softness/fyd2_model.hpp"
#include "loop_commands.hpp"

using namespace bioaware::runtime;
using bioaware::softness::defaultFyd2Model;
using bioaware::softness::defaultFydModel;

namespace {

using bioaware::runtime::test::cmd;
using bioaware::runtime::test::run;

Sample drain(DeviceLoop& loop) {
  Sample s, last;
  while (loop.popRecord(s)) last = s;
  return last;
}

std::unique_ptr<DeviceLoop> fydLoop() {
  const auto fyd = defaultFydModel();
  LoopOptions o;
  o.rate_hz = fyd.rate_hz;
  return std::make_unique<DeviceLoop>(defaultFyd2Model(), std::make_unique<FydDevice>(fyd, 5), o);
}

}  // namespace

TEST(FydDevice, CrownGoesToTheTable41PositionOfTheSpecimen) {
  const auto fyd = defaultFydModel();
  auto loop = fydLoop();
  EXPECT_EQ(loop->device().info().kind, "fyd");
  // Table 4.1: SS5 = 0.171 N/mm at crown 23.3 mm (the thesis's own pair, not our inverse).
  EXPECT_TRUE(run(*loop, cmd(Command::Type::Configure, 171.0)).accepted);
  EXPECT_TRUE(run(*loop, cmd(Command::Type::Start)).accepted);
  for (int k = 0; k < 10000; ++k) loop->tickOnce(1e-3);  // 10 s: ~3 mm/s over 15 mm
  const Sample s = drain(*loop);
  EXPECT_NEAR(s.crown_ref_m, 23.3e-3, 5e-6);  // the characterization is tabulated to 0.1 um/mm (4 digits)
  EXPECT_NEAR(s.crown_m, 23.3e-3, fyd.restart_m + 1e-4);  // within the comparator's restart band + noise
  EXPECT_TRUE(std::isnan(s.stretch_cmd_rad) && std::isnan(s.theta1_rad));  // no FYD-2 motors
  EXPECT_EQ(s.safety, 0);
}

TEST(FydDevice, APressGivesForceOverAreaOfTheIndenterCap) {
  auto loop = fydLoop();
  run(*loop, cmd(Command::Type::Start));  // SS3 by default: 0.118 N/mm at 8.6 mm
  EXPECT_TRUE(run(*loop, cmd(Command::Type::Press, 0.8)).accepted);
  const double slope = 118.0 / (2.0 * std::numbers::pi * 7.5e-3);  // k / (2 pi R), N/m^2 (table 4.1, R = 7.5 mm)
  int pairs = 0;
  double fmax = 0.0;
  Sample s;
  for (int k = 0; k < 3000; ++k) {
    loop->tickOnce(1e-3);
    while (loop->popRecord(s)) {
      fmax = std::max(fmax, s.force_N);
      if (!s.pair) continue;
      ++pairs;
      // 1 % area noise and 10 mN of force noise at >= 0.5 N: within 5 %.
      EXPECT_NEAR(s.pair_force_N / s.pair_area_m2, slope, 0.05 * slope) << s.pair_force_N << " N, " << s.pair_area_m2 * 1e6 << " mm2";
    }
  }
  EXPECT_GT(pairs, 3);
  EXPECT_NEAR(fmax, 0.8, 0.1);  // the finger stops at the requested force
}

TEST(FydDevice, RefusesFaManualAndBeyondItsRange) {
  auto loop = fydLoop();
  const auto fa = run(*loop, cmd(Command::Type::Configure, 5e7, ControlMode::Fa));
  EXPECT_FALSE(fa.accepted);
  EXPECT_NE(std::strstr(fa.reason, "FYD-2"), nullptr) << fa.reason;
  EXPECT_FALSE(run(*loop, cmd(Command::Type::Manual, 0.5)).accepted);
  EXPECT_FALSE(run(*loop, cmd(Command::Type::Configure, 1000.0)).accepted);  // 1 N/mm: beyond k(P) of the crown
  run(*loop, cmd(Command::Type::Start));
  EXPECT_FALSE(run(*loop, cmd(Command::Type::Press, 3.0)).accepted);  // beyond k_max R
}

TEST(FydDevice, TicksDoNotAllocate) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  auto loop = fydLoop();
  run(*loop, cmd(Command::Type::Start));
  run(*loop, cmd(Command::Type::Press, 0.8));
  for (int k = 0; k < 100; ++k) loop->tickOnce(1e-3);
  const long n = bioaware::test::countAllocations([&] {
    loop->submit(cmd(Command::Type::Configure, 67.0));
    for (int k = 0; k < 1000; ++k) loop->tickOnce(1e-3);
  });
  EXPECT_EQ(n, 0);
}

namespace {

struct BoardRig {
  bioaware::devices::SimulatedFyd2Board sim;
  bioaware::devices::SerialFyd2Board board;
  std::unique_ptr<DeviceLoop> loop;
  explicit BoardRig(double rate = 100.0) {
    bioaware::devices::Fyd2SerialConfig c;
    c.device = sim.devicePath();
    c.reply_timeout = std::chrono::milliseconds(30);
    EXPECT_EQ(board.open(c), bioaware::devices::BoardStatus::Ok) << board.lastError();
    const auto m = defaultFyd2Model();
    board.setMotorPositions({m.stretch_min_rad, -m.stretch_min_rad});  // as `serve` does before the loop
    LoopOptions o;
    o.rate_hz = rate;
    loop = std::make_unique<DeviceLoop>(
        m, boardFyd2Device(m, board, Fyd2ControllerFamily::Improved, rate, {0.0, 0.0}, c.device), o);
  }
};

int counts(double rad) { return int(std::lround(rad * 4096.0 / (2.0 * std::numbers::pi))); }

}  // namespace

TEST(Fyd2Board, MotorsAtPlusMinusThetaAndTheLoadCellRead) {
  BoardRig rig;
  DeviceLoop& loop = *rig.loop;
  EXPECT_FALSE(run(loop, cmd(Command::Type::Configure, 5e7, ControlMode::Fa)).accepted);  // no camera
  EXPECT_TRUE(run(loop, cmd(Command::Type::Start)).accepted);
  const auto press = run(loop, cmd(Command::Type::Press, 1.0));
  EXPECT_FALSE(press.accepted);
  EXPECT_NE(std::strstr(press.reason, "subject"), nullptr) << press.reason;
  EXPECT_TRUE(run(loop, cmd(Command::Type::Manual, 40.0 * std::numbers::pi / 180.0)).accepted);
  for (int k = 0; k < 60; ++k) loop.tickOnce(1e-2);  // 0.6 s: 200 deg/s rate limit from 10 deg
  rig.sim.setLoad_g(100.0);
  loop.tickOnce(1e-2);
  loop.tickOnce(1e-2);
  const Sample s = drain(loop);
  const auto st = rig.sim.state();
  EXPECT_EQ(s.safety, 0) << loop.safetyName(s.safety);
  EXPECT_NEAR(s.stretch_cmd_rad, 40.0 * std::numbers::pi / 180.0, 1e-9);
  // Motor 1 at +theta_s, motor 2 at -theta_s, in encoder counts on the wire.
  EXPECT_EQ(st.target_counts[0], counts(s.stretch_cmd_rad));
  EXPECT_EQ(st.target_counts[1], -counts(s.stretch_cmd_rad));
  EXPECT_NEAR(s.stretch_measured_rad, s.stretch_cmd_rad, 2.0 * std::numbers::pi / 4096.0);  // one count
  EXPECT_NEAR(s.theta2_rad, -s.theta1_rad, 1e-12);
  EXPECT_NEAR(s.force_N, 0.1 * 9.80665, 1e-3);
  EXPECT_TRUE(std::isnan(s.depth_true_m));  // a real device: no truth
  rig.sim.setLoad_g(0.0);
}

TEST(Fyd2Board, TicksDoNotAllocate) {
  // Three serial transactions a tick: the driver's "no allocation after open()"
  // (docs/devices.md), measured here through the loop; the counter is process-wide, so it
  // covers the simulated board's thread too.
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  BoardRig rig;
  DeviceLoop& loop = *rig.loop;
  run(loop, cmd(Command::Type::Start));
  for (int k = 0; k < 10; ++k) loop.tickOnce(1e-2);
  const long n = bioaware::test::countAllocations([&] {
    loop.submit(cmd(Command::Type::Configure, 500.0));
    for (int k = 0; k < 100; ++k) loop.tickOnce(1e-2);
  });
  EXPECT_EQ(n, 0);
  EXPECT_EQ(drain(loop).safety, 0);
}

TEST(Fyd2Board, ASilentBoardBecomesAFaultWithoutHanging) {
  BoardRig rig;
  DeviceLoop& loop = *rig.loop;
  run(loop, cmd(Command::Type::Start));
  bioaware::devices::Fyd2SimFaults f;
  f.silent = true;
  rig.sim.setFaults(f);
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 5; ++k) loop.tickOnce(1e-2);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Sample s = drain(loop);
  EXPECT_EQ(LoopState(s.state), LoopState::Fault);
  EXPECT_STREQ(loop.safetyName(s.safety), "board_timeout");
  EXPECT_LT(took, 2.0);  // a watchdog bound, not a timing assertion: one timeout, then the board is left alone
  EXPECT_FALSE(run(loop, cmd(Command::Type::Start)).accepted);  // latched
  rig.sim.setFaults({});
  EXPECT_TRUE(run(loop, cmd(Command::Type::Reset)).accepted);
  for (int k = 0; k < 3; ++k) loop.tickOnce(1e-2);
  EXPECT_EQ(drain(loop).safety, 0);  // the board answers again
}

TEST(Fyd2Board, ADisconnectedBoardBecomesAFault) {
  BoardRig rig;
  DeviceLoop& loop = *rig.loop;
  run(loop, cmd(Command::Type::Start));
  loop.tickOnce(1e-2);
  rig.sim.disconnect();
  for (int k = 0; k < 5; ++k) loop.tickOnce(1e-2);
  const Sample s = drain(loop);
  EXPECT_EQ(LoopState(s.state), LoopState::Fault);
  EXPECT_STREQ(loop.safetyName(s.safety), "board_disconnected");
  EXPECT_TRUE(run(loop, cmd(Command::Type::Stop)).accepted);  // stop always works
}

TEST(Fyd2Board, AStopRequestEndsTheLoopAndStopsTheMotors) {
  // The loop's thread polls bioaware::stopRequested() every tick (SIGINT, SIGTERM): it ends
  // within a period and sends the board STOP, so a Ctrl-C never leaves the motors driven.
  BoardRig rig;
  DeviceLoop& loop = *rig.loop;
  EXPECT_TRUE(run(loop, cmd(Command::Type::Start)).accepted);
  EXPECT_TRUE(run(loop, cmd(Command::Type::Manual, 30.0 * std::numbers::pi / 180.0)).accepted);
  for (int k = 0; k < 5; ++k) loop.tickOnce(1e-2);
  EXPECT_FALSE(rig.sim.state().stopped);  // driven to the set-point
  loop.startThread();
  bioaware::requestStop();
  for (int i = 0; i < 200 && loop.running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const bool ended = !loop.running();
  bioaware::clearStopRequest();
  loop.stopThread();
  EXPECT_TRUE(ended) << "the loop did not end on a stop request";
  EXPECT_TRUE(rig.sim.state().stopped);
}
