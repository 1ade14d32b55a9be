// The Net F/T client, the FYD-2 serial driver and the qb driver through every fault kind their
// links can show: each call bounded, a clear status during the fault, data again after it (the
// Net F/T by asking the restarted server again, the serial drivers by reopening the port).
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

#include "bioaware/devices/netft.hpp"
#include "bioaware/devices/netft_fake_server.hpp"
#include "device_faults.hpp"
#include "devices/serial_watchdog.hpp"

namespace bioaware::faults {
namespace {

using namespace std::chrono_literals;

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

/// A serial link's run under `kind`: data again after it, every call within its bound, and the
/// fault reported as `status` (nullptr: absorbed, every call ok); a hangup reopened.
void expectReportedAndRecovered(const LinkRun& r, FaultKind kind, const char* status) {
  std::string seq;
  for (const auto& s : r.statuses) seq += s + " > ";
  EXPECT_TRUE(r.recovered) << toString(kind) << ": " << seq << r.counters;
  EXPECT_LE(r.longest_call_s, r.call_bound_s + 0.5) << toString(kind);
  if (status) {
    EXPECT_TRUE(contains(r.statuses, status)) << toString(kind) << ": " << seq;
  } else {
    EXPECT_EQ(r.statuses, std::vector<std::string>{"ok"}) << toString(kind) << ": " << seq;  // absorbed
  }
  if (kind == FaultKind::Disconnect) EXPECT_TRUE(contains(r.statuses, "reopened"));
}

TEST(NetFtFaults, EveryFaultIsReportedAndTheStreamComesBack) {
  devices::test::Watchdog watchdog(60s);
  for (FaultKind kind : allFaultKinds()) {
    const LinkRun r = runNetFtUnderFault(kind);
    const std::string what = toString(kind);
    EXPECT_TRUE(r.recovered) << what << ": " << r.counters;
    EXPECT_TRUE(r.data_correct) << what;  // nothing but the source's records, in order
    EXPECT_LE(r.longest_call_s, r.call_bound_s + 0.5) << what;  // bounded (slack: a loaded machine)
    const bool times_out = kind == FaultKind::Delay || kind == FaultKind::Disconnect;
    EXPECT_EQ(contains(r.statuses, "timeout") || contains(r.statuses, "socket_error"), times_out) << what;
  }
}

TEST(NetFtFaults, JunkWithARandomSequenceNumberNoLongerBlocksTheStream) {
  // Before the fix a 36-byte junk datagram decoded as a record whose sequence number was far
  // ahead: it was delivered, and every real packet after it was "late" and dropped.
  devices::test::Watchdog watchdog(30s);
  const LinkRun r = runNetFtUnderFault(FaultKind::Spike);
  std::cout << r.counters << "\n";
  EXPECT_TRUE(r.recovered && r.data_correct);
  EXPECT_NE(r.counters.find("implausible"), std::string::npos);
  EXPECT_EQ(r.counters.find("implausible 0,"), std::string::npos);  // some were seen and dropped
}

TEST(NetFtFaults, ARebootedSequenceIsResynchronizedNotDroppedAsLate) {
  devices::test::Watchdog watchdog(30s);
  const LinkRun r = runNetFtUnderFault(FaultKind::ClockJump);
  EXPECT_TRUE(r.recovered);
  EXPECT_NE(r.counters.find("implausible 1, resyncs 1"), std::string::npos) << r.counters;  // one packet to confirm
  EXPECT_NE(r.counters.find("reordered 0"), std::string::npos) << r.counters;
}

TEST(NetFtFaults, AFloodOfJunkCannotHoldReadPastItsTimeout) {
  // Only junk after the first packet (every real one dropped): read() used to poll again
  // after each bad packet with a fresh timeout, so a steady flood held it forever.
  devices::test::Watchdog watchdog(30s);
  devices::FakeNetFtFaults f;
  f.drop_every = 1;
  f.garbage_every = 1;
  devices::FakeNetFtServer server([](std::uint32_t) { return Eigen::Matrix<double, 6, 1>::Zero().eval(); }, 1e6, 1e6, f, 4,
                                  0.0002, 10.0);
  devices::NetFtConfig c;
  c.host = "127.0.0.1";
  c.port = server.port();
  c.timeout_s = 0.1;
  devices::NetFtClient client(c);
  client.startStreaming();
  devices::NetFtSample s;
  client.read(s);  // the first packet is real
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(client.read(s), devices::ReadStatus::Timeout);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(took, 1.0);  // 0.1 s timeout; 1 s = not hung
  EXPECT_GT(client.stats().malformed + client.stats().implausible, 10u);
  client.stopStreaming();
}

TEST(SerialFaults, EveryFaultIsReportedAndTheLinkComesBack) {
  devices::test::Watchdog watchdog(60s);
  const std::pair<FaultKind, const char*> expected[] = {
      {FaultKind::Drop, "timeout"},       {FaultKind::Freeze, nullptr}, {FaultKind::Spike, nullptr},
      {FaultKind::NaN, "bad checksum"},  {FaultKind::Delay, "timeout"}, {FaultKind::Disconnect, "disconnected"}};
  for (const auto& [kind, status] : expected) expectReportedAndRecovered(runSerialUnderFault(kind), kind, status);
}

TEST(QbFaults, ADroppedAndACorruptedFrameAndTheRestAreReportedAndTheLinkComesBack) {
  devices::test::Watchdog watchdog(60s);
  const std::pair<FaultKind, const char*> expected[] = {{FaultKind::Drop, "timeout"},
                                                        {FaultKind::NaN, "bad_checksum"},
                                                        {FaultKind::Spike, nullptr},
                                                        {FaultKind::Delay, "timeout"},
                                                        {FaultKind::Disconnect, "disconnected"}};
  for (const auto& [kind, status] : expected) expectReportedAndRecovered(runQbUnderFault(kind), kind, status);
}

TEST(DeviceFaults, MatrixRows) {
  devices::test::Watchdog watchdog(120s);
  const auto rows = deviceFaultMatrix();
  for (const auto& r : rows) std::cout << r.component << " x " << toString(r.fault) << ": " << r.detail << "\n";
  std::cout << matrixTable(rows);
  int survived = 0;
  for (const auto& r : rows) survived += r.survived;
  EXPECT_EQ(rows.size(), 18u);
  EXPECT_EQ(survived, 18);
}

}  // namespace
}  // namespace bioaware::faults
