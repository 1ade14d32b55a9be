// The FYD-2 board driver against the simulated board on a pseudo-terminal: the commands, and
// timeouts, garbage, corrupted checksums, partial and stale frames, hangups. Each test runs
// under a watchdog: a driver call that hung would abort the test binary instead of stalling CI.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "bioaware/devices/fyd2_board.hpp"
#include "bioaware/devices/fyd2_board_sim.hpp"
#include "devices/serial_watchdog.hpp"

using namespace bioaware::devices;
using namespace std::chrono_literals;

namespace {

class BoardTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Fyd2SerialConfig config;
    config.device = sim_.devicePath();
    config.reply_timeout = 300ms;  // generous: the machine may be loaded
    ASSERT_EQ(board_.open(config), BoardStatus::Ok) << board_.lastError();
  }
  test::Watchdog watchdog_{10s};
  SimulatedFyd2Board sim_;
  SerialFyd2Board board_;
};

}  // namespace

TEST_F(BoardTest, Commands) {
  std::uint8_t protocol = 0, firmware = 0;
  ASSERT_EQ(board_.ping(protocol, firmware), BoardStatus::Ok);
  EXPECT_EQ(protocol, fyd2::kProtocolVersion);
  EXPECT_EQ(firmware, 3);

  // 1.5 turns and -0.25 turn: 6144 and -1024 counts; the 12-bit encoders read 2048 and 3072.
  ASSERT_EQ(board_.setMotorPositions({3.0 * M_PI, -0.5 * M_PI}), BoardStatus::Ok);
  EXPECT_EQ(sim_.state().target_counts[0], 6144);
  EXPECT_EQ(sim_.state().target_counts[1], -1024);
  EXPECT_FALSE(sim_.state().stopped);
  EncoderReading enc;
  ASSERT_EQ(board_.readEncoders(enc), BoardStatus::Ok);
  EXPECT_EQ(enc.counts[0], 2048);
  EXPECT_EQ(enc.counts[1], 3072);
  EXPECT_NEAR(enc.angle_rad[0], M_PI, 1e-12);
  EXPECT_NEAR(enc.angle_rad[1], 1.5 * M_PI, 1e-12);

  ASSERT_EQ(board_.setMotorCurrents({0.25, -0.5}), BoardStatus::Ok);
  EXPECT_EQ(sim_.state().current_mA[0], 250);
  EXPECT_EQ(sim_.state().current_mA[1], -500);

  sim_.setLoad_g(250.0);
  LoadCellReading load;
  ASSERT_EQ(board_.readLoadCell(load), BoardStatus::Ok);
  EXPECT_DOUBLE_EQ(load.load_g, 250.0);
  EXPECT_NEAR(load.force_N, 0.250 * 9.80665, 1e-12);
  EXPECT_FALSE(load.over_range);
  sim_.setLoad_g(900.0);
  ASSERT_EQ(board_.readLoadCell(load), BoardStatus::Ok);
  EXPECT_TRUE(load.over_range);
  EXPECT_DOUBLE_EQ(load.load_g, 780.0);

  ASSERT_EQ(board_.stop(), BoardStatus::Ok);
  EXPECT_TRUE(sim_.state().stopped);
  EXPECT_EQ(sim_.state().current_mA[0], 0);
  EXPECT_EQ(board_.counters().ok, 7u);
}

TEST_F(BoardTest, OutOfRangeCommandsAreRefusedBeforeSending) {
  const auto before = sim_.state().requests;
  EXPECT_EQ(board_.setMotorCurrents({1.5, 0.0}), BoardStatus::InvalidArgument);  // max 1 A
  EXPECT_EQ(board_.setMotorCurrents({NAN, 0.0}), BoardStatus::InvalidArgument);
  EXPECT_EQ(board_.setMotorPositions({0.0, 1e9}), BoardStatus::InvalidArgument);
  EXPECT_EQ(sim_.state().requests, before);
}

TEST_F(BoardTest, SilentBoardTimesOut) {
  sim_.setFaults({.silent = true});
  LoadCellReading load;
  load.load_g = -1;
  EXPECT_EQ(board_.readLoadCell(load), BoardStatus::Timeout);
  EXPECT_EQ(load.load_g, -1);  // untouched on failure
  EXPECT_EQ(board_.counters().timeouts, 1u);
  sim_.setFaults({});
  EXPECT_EQ(board_.readLoadCell(load), BoardStatus::Ok);  // the link recovers
}

TEST_F(BoardTest, SlowBoardTimesOutThenItsLateReplyIsSkipped) {
  sim_.setFaults({.reply_delay_ms = 600, .faulty_replies = 1});
  EncoderReading enc;
  EXPECT_EQ(board_.readEncoders(enc), BoardStatus::Timeout);
  std::this_thread::sleep_for(400ms);  // the late encoder reply is now waiting in the port
  LoadCellReading load;
  EXPECT_EQ(board_.readLoadCell(load), BoardStatus::Ok);
  EXPECT_GT(board_.counters().drained_bytes + board_.counters().stale_frames, 0u);
}

TEST_F(BoardTest, GarbageAndStaleFramesBeforeTheReply) {
  sim_.setFaults({.garbage_before = 23, .stale_reply_first = true});
  sim_.setLoad_g(100.0);
  LoadCellReading load;
  ASSERT_EQ(board_.readLoadCell(load), BoardStatus::Ok);
  EXPECT_DOUBLE_EQ(load.load_g, 100.0);
  EXPECT_GT(board_.counters().parser.garbage_bytes, 0u);
  EXPECT_EQ(board_.counters().stale_frames, 1u);
}

TEST_F(BoardTest, CorruptedChecksumIsReported) {
  sim_.setFaults({.corrupt_checksum = true});
  EncoderReading enc;
  EXPECT_EQ(board_.readEncoders(enc), BoardStatus::BadChecksum);
  EXPECT_EQ(board_.counters().bad_checksums, 1u);
  sim_.setFaults({});
  EXPECT_EQ(board_.readEncoders(enc), BoardStatus::Ok);
}

TEST_F(BoardTest, RetryAbsorbsOneCorruptedReply) {
  SerialFyd2Board board;
  Fyd2SerialConfig config;
  config.device = sim_.devicePath();
  config.reply_timeout = 300ms;
  config.attempts = 2;
  ASSERT_EQ(board.open(config), BoardStatus::Ok);
  sim_.setFaults({.corrupt_checksum = true, .faulty_replies = 1});
  sim_.setLoad_g(42.0);
  LoadCellReading load;
  ASSERT_EQ(board.readLoadCell(load), BoardStatus::Ok);
  EXPECT_DOUBLE_EQ(load.load_g, 42.0);
  EXPECT_EQ(board.counters().parser.bad_checksums, 1u);
  EXPECT_EQ(board.counters().bad_checksums, 0u);  // the transaction as a whole succeeded
  EXPECT_EQ(sim_.state().requests, 2u);
}

TEST_F(BoardTest, PartialReplyTimesOut) {
  sim_.setFaults({.partial_reply = true});
  EXPECT_EQ(board_.stop(), BoardStatus::Timeout);
  sim_.setFaults({});
  EXPECT_EQ(board_.stop(), BoardStatus::Ok);  // the half frame is not glued to the next reply
}

TEST_F(BoardTest, BoardRefusesCorruptedRequests) {
  // Write a request with a bad CRC straight to the port: the board NACKs it.
  SerialPort raw;
  ASSERT_EQ(raw.open(sim_.devicePath(), 115200), IoStatus::Ok);
  std::uint8_t bad[] = {fyd2::kStartByte, 0, fyd2::kPing, 0x00, 0x00};
  ASSERT_EQ(raw.writeAll(bad, sizeof bad, deadlineIn(500ms)), IoStatus::Ok);
  fyd2::FrameParser parser;
  int nacks = 0;
  for (int k = 0; k < 10 && nacks == 0; ++k) {
    std::uint8_t in[64];
    std::size_t got = 0;
    if (raw.readSome(in, sizeof in, got, deadlineIn(500ms)) != IoStatus::Ok) break;
    for (std::size_t i = 0; i < got; ++i) {
      parser.feed(in[i], [&](const fyd2::Frame& f) {
        nacks += f.command == fyd2::kNack && f.payload[1] == fyd2::kChecksum;
      });
    }
  }
  EXPECT_EQ(nacks, 1);
  EXPECT_EQ(sim_.state().bad_frames, 1u);
}

TEST_F(BoardTest, DisconnectIsReportedNotHung) {
  std::uint8_t a, b;
  ASSERT_EQ(board_.ping(a, b), BoardStatus::Ok);
  sim_.disconnect();
  EXPECT_EQ(board_.ping(a, b), BoardStatus::Disconnected);
  EncoderReading enc;
  EXPECT_EQ(board_.readEncoders(enc), BoardStatus::Disconnected);
  EXPECT_EQ(board_.stop(), BoardStatus::Disconnected);
}

TEST(Fyd2BoardOpen, MissingDeviceAndClosedPort) {
  test::Watchdog watchdog(10s);
  SerialFyd2Board board;
  Fyd2SerialConfig config;
  config.device = "/nonexistent/ttyFYD2";
  EXPECT_EQ(board.open(config), BoardStatus::IoError);
  EXPECT_NE(board.lastError().find("/nonexistent/ttyFYD2"), std::string::npos) << board.lastError();
  std::uint8_t a, b;
  EXPECT_EQ(board.ping(a, b), BoardStatus::Disconnected);  // never opened
  config.device = "/dev/null";  // not a tty
  EXPECT_EQ(board.open(config), BoardStatus::IoError);
  config.baud = 12345;
  EXPECT_EQ(board.open(config), BoardStatus::IoError);
  EXPECT_NE(board.lastError().find("baud"), std::string::npos);
}
