// The bridge's F/T sources: the simulated sensor's samples and contacts on its patch; the Net F/T
// source's wrenches, counters and bias request against the fake Net F/T on loopback.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bioaware/core/error.hpp"
#include "bioaware/devices/netft_fake_server.hpp"
#include "bioaware/ftsense/contact.hpp"
#include "bioaware/network/ft_source.hpp"
#include "bioaware/network/messages.hpp"

using namespace bioaware;
using namespace bioaware::network;

TEST(SimulatedFtSource, SamplesAreStampedCountedAndTheirContactsLieOnThePatch) {
  // Pressed 0.1 s, released 0.1 s at 200 Hz: about 20 samples each way.
  SimulatedFtSource src(200.0, 3, 0.1, 0.1);
  EXPECT_EQ(src.frameId(), "ft_sensor");
  const auto& sphere = std::get<ftsense::Sphere>(src.patch().shape);
  ftsense::ContactOptions copts;
  copts.min_force_N = src.minForce();
  int contacts = 0, released = 0;
  FtSample s;
  double last_stamp = 0.0;
  for (std::uint32_t k = 0; k < 120; ++k) {
    ASSERT_EQ(src.next(s), FtRead::Ok);
    EXPECT_EQ(s.sequence, k);
    EXPECT_GE(s.stamp, last_stamp);
    last_stamp = s.stamp;
    ASSERT_TRUE(s.wrench.allFinite());
    const ftsense::SensorWrench w{s.wrench.head<3>(), s.wrench.tail<3>()};
    const ftsense::ContactResult r = ftsense::contact(src.patch(), w, copts);
    if (r.contact()) {
      ++contacts;
      EXPECT_NEAR((r.point_m - src.patch().center_m).norm(), sphere.radius_m, 1e-4);  // on the 10 mm sphere
      EXPECT_GE(w.force_N.norm(), 0.4);  // the demo presses 0.5..1.5 N
    } else {
      ++released;
      EXPECT_LT(w.force_N.norm(), src.minForce());  // released: the sensor noise only
    }
  }
  EXPECT_GT(contacts, 10);
  EXPECT_GT(released, 10);
  EXPECT_LE(std::abs(s.stamp - wallClock()), 1.0);  // on the system clock
}

TEST(SimulatedFtSource, RefusesRatesOutOfRange) {
  EXPECT_THROW(SimulatedFtSource(5.0), InputError);
  EXPECT_THROW(SimulatedFtSource(2e4), InputError);
  EXPECT_THROW(SimulatedFtSource(500.0, 1, 0.0, 1.0), InputError);
}

TEST(NetFtSource, DeliversTheDevicesWrenchesWithItsSequence) {
  auto wrench = [](std::uint32_t seq) {
    Eigen::Matrix<double, 6, 1> w;
    w << 0.1, -0.2, -1.5 - 1e-3 * (seq % 10), 0.002, -0.001, 0.0005;
    return w;
  };
  devices::FakeNetFtServer fake(wrench, 1e6, 1e6, {}, 4, 0.001, 20.0);
  server::NetFtContactOptions o;
  o.netft.host = "127.0.0.1";
  o.netft.port = fake.port();
  o.netft.timeout_s = 0.1;
  NetFtSource src(o);
  EXPECT_EQ(src.minForce(), 0.05);
  FtSample s;
  int got = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  std::uint32_t last_seq = 0;
  while (got < 50 && std::chrono::steady_clock::now() < end) {
    if (src.next(s) != FtRead::Ok) continue;
    EXPECT_NEAR((s.wrench - wrench(s.sequence)).norm(), 0.0, 2e-6);
    if (got > 0) {
      EXPECT_GT(s.sequence, last_seq);
    }
    last_seq = s.sequence;
    ++got;
  }
  EXPECT_EQ(got, 50);
  EXPECT_GE(src.stats().records, 50u);
  const auto cmds = fake.commands();
  ASSERT_GE(cmds.size(), 1u);
  EXPECT_EQ(cmds[0], std::uint16_t(devices::RdtCommand::StartRealtime));
}

TEST(NetFtSource, AsksForTheDeviceBiasFirstWhenConfigured) {
  devices::FakeNetFtServer fake([](std::uint32_t) { return Eigen::Matrix<double, 6, 1>::Ones().eval(); }, 1e6, 1e6);
  server::NetFtContactOptions o;
  o.netft.host = "127.0.0.1";
  o.netft.port = fake.port();
  o.bias = true;
  NetFtSource src(o);
  FtSample s;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while (src.next(s) != FtRead::Ok && std::chrono::steady_clock::now() < end) {
  }
  const auto cmds = fake.commands();
  ASSERT_GE(cmds.size(), 2u);
  EXPECT_EQ(cmds[0], std::uint16_t(devices::RdtCommand::SetSoftwareBias));
  EXPECT_EQ(cmds[1], std::uint16_t(devices::RdtCommand::StartRealtime));
}

TEST(NetFtSource, BadHostNamesTheField) {
  server::NetFtContactOptions o;
  o.netft.host = "no-such-host.invalid";
  try {
    NetFtSource src(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "netft.host");
  }
}
