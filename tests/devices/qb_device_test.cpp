// The qb driver against the firmware simulator on a real pty: every command, and a wrong id,
// garbage, corrupted and dropped frames, a device that stops answering mid-session, a frame
// with a bad checksum sent to the device, and the cable pulled. Each test under a watchdog.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include "bioaware/devices/qb_device.hpp"
#include "bioaware/devices/qb_firmware_sim.hpp"
#include "bioaware/devices/qbmove_reader.hpp"
#include "bioaware/devices/serial_port.hpp"
#include "devices/serial_watchdog.hpp"

using namespace bioaware::devices;
using namespace std::chrono_literals;

namespace {

/// A test double behind the firmware: each powered motor at its reference at once, the shaft
/// their mean, a current of 1 mA per tick of its last move; what the protocol tests need.
class InstantPlant final : public QbPlant {
 public:
  const char* kind() const override { return "qbmove"; }
  std::string describe() const override { return "Sensors: 3\r\n"; }
  int sensors() const override { return 3; }
  double step_s() const override { return 1e-3; }
  void step(std::uint8_t activation, const std::array<std::int32_t, 2>& ref) override {
    for (std::size_t i = 0; i < 2; ++i) {
      if (!((activation >> i) & 1) || ref[i] == pos_[i]) continue;
      current_[i] = static_cast<std::int16_t>(std::clamp(ref[i] - pos_[i], -30000, 30000));
      pos_[i] = ref[i];
    }
  }
  std::array<std::int32_t, 2> motorTicks() const override { return pos_; }
  void measurements(std::int16_t* t) const override {
    t[0] = std::int16_t(pos_[0]);
    t[1] = std::int16_t(pos_[1]);
    t[2] = std::int16_t((pos_[0] + pos_[1]) / 2);
  }
  std::array<std::int16_t, 2> currents_mA() const override { return current_; }
  bool positionAndStiffness(std::int16_t p, std::int16_t s, std::array<std::int32_t, 2>& r) const override {
    r = {p + s / 4, p - s / 4};  // a maximum co-contraction of 8192 ticks
    return true;
  }
  std::array<std::int32_t, 2> referenceLimits() const override { return {20000, 20000}; }

 private:
  std::array<std::int32_t, 2> pos_{100, -200};
  std::array<std::int16_t, 2> current_{};
};

class QbDeviceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sim_.startThread();
    ASSERT_EQ(dev_.open(config()), QbStatus::Ok) << dev_.lastError();
  }
  QbSerialConfig config(int id = 5) const {
    QbSerialConfig c;
    c.port = sim_.devicePath();
    c.id = id;
    c.reply_timeout = 250ms;  // generous: a loaded machine
    c.attempts = 3;
    return c;
  }
  /// Waits until the firmware's loop has stepped the plant past now.
  void settle() {
    const double t = sim_.simulated_s();
    for (int i = 0; i < 200 && sim_.simulated_s() < t + 0.005; ++i) std::this_thread::sleep_for(1ms);
  }
  test::Watchdog watchdog_{20s};
  QbFirmwareSim sim_{std::make_unique<InstantPlant>(), 5};
  QbDevice dev_;
};

}  // namespace

TEST_F(QbDeviceTest, EveryCommand) {
  EXPECT_EQ(dev_.ping(), QbStatus::Ok);
  std::string info;
  ASSERT_EQ(dev_.getInfo(info), QbStatus::Ok);
  EXPECT_NE(info.find("ID: 5"), std::string::npos) << info;
  EXPECT_STREQ(qbKindFromInfo(info), "qbmove");

  std::uint8_t act = 9;
  ASSERT_EQ(dev_.getActivation(act), QbStatus::Ok);
  EXPECT_EQ(act, 0);
  // Inputs while off are stored (read back) but not followed.
  ASSERT_EQ(dev_.setInputs(1000, -1000), QbStatus::Ok);
  std::array<std::int16_t, 2> in{};
  ASSERT_EQ(dev_.getInputs(in), QbStatus::Ok);
  EXPECT_EQ(in, (std::array<std::int16_t, 2>{1000, -1000}));
  settle();
  QbPositions m;
  ASSERT_EQ(dev_.getMeasurements(m), QbStatus::Ok);
  ASSERT_EQ(m.count, 3);
  EXPECT_EQ(m.ticks[0], 100);
  EXPECT_EQ(m.ticks[1], -200);
  // Switched on, the firmware holds the motors where they are (the reference reset to them).
  ASSERT_EQ(dev_.activate(true), QbStatus::Ok);
  ASSERT_EQ(dev_.getInputs(in), QbStatus::Ok);
  EXPECT_EQ(in, (std::array<std::int16_t, 2>{100, -200}));
  ASSERT_EQ(dev_.setInputs(3000, -2000), QbStatus::Ok);
  settle();
  std::array<std::int16_t, 2> mA{};
  ASSERT_EQ(dev_.getCurrentsAndMeasurements(mA, m), QbStatus::Ok);
  EXPECT_EQ(m.ticks[0], 3000);
  EXPECT_EQ(m.ticks[1], -2000);
  EXPECT_EQ(m.ticks[2], 500);
  EXPECT_EQ(mA[0], 2900);  // the move's size: this plant's "load"
  EXPECT_EQ(mA[1], -1800);
  ASSERT_EQ(dev_.getCurrents(mA), QbStatus::Ok);
  // Position and stiffness: references p +- s/4 in this plant.
  ASSERT_EQ(dev_.setPositionAndStiffness(400, 8000), QbStatus::Ok);
  ASSERT_EQ(dev_.getInputs(in), QbStatus::Ok);
  EXPECT_EQ(in, (std::array<std::int16_t, 2>{2400, -1600}));
  ASSERT_EQ(dev_.activate(false), QbStatus::Ok);
  ASSERT_EQ(dev_.getActivation(act), QbStatus::Ok);
  EXPECT_EQ(act, 0);
  EXPECT_EQ(sim_.counters().rejected(), 0u);
  EXPECT_GT(sim_.counters().served, 14u);
}

TEST_F(QbDeviceTest, TicksAreRadiansOfTwoToTheSixteenATurn) {
  EXPECT_NEAR(dev_.ticksToRad(16384), std::numbers::pi / 2, 1e-15);
  std::int16_t t = 0;
  ASSERT_TRUE(dev_.radToTicks(-std::numbers::pi / 4, t));
  EXPECT_EQ(t, -8192);
  EXPECT_FALSE(dev_.radToTicks(4.0, t));   // beyond int16 at this resolution
  EXPECT_FALSE(dev_.radToTicks(std::nan(""), t));
  EXPECT_NEAR(qbTicksToRad(1, 3), 2 * std::numbers::pi / 8192, 1e-15);  // resolution 3: 8192 a turn
}

TEST_F(QbDeviceTest, AWrongIdTimesOutAndTheDeviceIgnoresIt) {
  QbDevice other;
  ASSERT_EQ(other.open(config(6)), QbStatus::Ok);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(other.ping(), QbStatus::Timeout);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(took, 3 * 0.25 + 0.5);  // attempts x timeout, never more
  EXPECT_GE(sim_.counters().other_ids, 3u);
  EXPECT_EQ(other.counters().timeouts, 1u);
  EXPECT_EQ(dev_.ping(), QbStatus::Ok);  // its own id still answers
}

TEST_F(QbDeviceTest, GarbageBeforeEveryReplyIsSkipped) {
  sim_.setFaults({.garbage_before = 40});
  for (int k = 0; k < 10; ++k) EXPECT_EQ(dev_.ping(), QbStatus::Ok);
  std::array<std::int16_t, 2> in{};
  EXPECT_EQ(dev_.getInputs(in), QbStatus::Ok);
  EXPECT_GT(dev_.counters().parser.garbage_bytes, 300u);
  EXPECT_EQ(dev_.counters().timeouts, 0u);
}

TEST_F(QbDeviceTest, CorruptedRepliesAreRetriedAndReportedWhenAllAre) {
  sim_.setFaults({.corrupt_replies = true, .count = 2});
  EXPECT_EQ(dev_.ping(), QbStatus::Ok);  // the third attempt is clean
  EXPECT_GE(dev_.counters().parser.bad_checksums, 2u);
  sim_.setFaults({.corrupt_replies = true});
  EXPECT_EQ(dev_.ping(), QbStatus::BadChecksum);
  sim_.setFaults({});
  EXPECT_EQ(dev_.ping(), QbStatus::Ok);
}

TEST_F(QbDeviceTest, ADroppedRequestIsRetried) {
  sim_.setFaults({.drop_requests = true, .count = 1});
  EXPECT_EQ(dev_.ping(), QbStatus::Ok);
  EXPECT_EQ(sim_.counters().faulted, 1u);
  EXPECT_EQ(dev_.counters().timeouts, 0u);  // a retry, not a failed transaction
}

TEST_F(QbDeviceTest, ADeviceThatStopsAnsweringMidSessionTimesOutWithinItsBound) {
  QbmoveReader reader(dev_, 100.0);
  QbmoveSample s;
  for (int k = 0; k < 5; ++k) ASSERT_EQ(reader.read(s), QbStatus::Ok);
  sim_.setFaults({.silent = true});
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(reader.read(s), QbStatus::Timeout);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 3 * 0.25 + 0.5);
  EXPECT_EQ(reader.failed(), 1u);
  sim_.setFaults({});
  EXPECT_EQ(reader.read(s), QbStatus::Ok);  // and back
}

TEST_F(QbDeviceTest, TheDeviceDropsAFrameWithABadChecksumAndResynchronises) {
  SerialPort raw;
  ASSERT_EQ(raw.open(sim_.devicePath(), 460800), IoStatus::Ok);
  // A GetActivate frame with a wrong checksum, then garbage, then a good ping.
  const std::uint8_t bad[] = {0x3A, 0x3A, 5, 2, qb::kGetActivate, 0x00, 0x11, 0x3A, 0x42};
  ASSERT_EQ(raw.writeAll(bad, sizeof bad, deadlineIn(100ms)), IoStatus::Ok);
  raw.close();
  EXPECT_EQ(dev_.ping(), QbStatus::Ok);
  EXPECT_EQ(sim_.counters().bad_checksums, 1u);
  EXPECT_EQ(sim_.counters().rejected(), 1u);
}

TEST_F(QbDeviceTest, UnpluggedIsDisconnectedAtOnce) {
  ASSERT_EQ(dev_.ping(), QbStatus::Ok);
  sim_.hangup();
  QbStatus s = QbStatus::Ok;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 20 && s != QbStatus::Disconnected; ++k) s = dev_.ping();
  EXPECT_EQ(s, QbStatus::Disconnected);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 3.0);
}

TEST(QbDevice, AMissingPortSaysWhich) {
  QbDevice dev;
  QbSerialConfig c;
  c.port = "/dev/no-such-qbmove";
  EXPECT_EQ(dev.open(c), QbStatus::IoError);
  EXPECT_NE(dev.lastError().find("/dev/no-such-qbmove"), std::string::npos);
  EXPECT_EQ(dev.ping(), QbStatus::Disconnected);
  c.id = 0;
  EXPECT_EQ(dev.open(c), QbStatus::InvalidArgument);
}

TEST(QbDevice, KindsFromTheInfoText) {
  EXPECT_STREQ(qbKindFromInfo("bioaware firmware simulator: softhand\r\n"), "softhand");
  EXPECT_STREQ(qbKindFromInfo("QBMOVE advanced"), "qbmove");
  EXPECT_STREQ(qbKindFromInfo("something else"), "unknown");
}
