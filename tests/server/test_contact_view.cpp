// The Contact page's message from a session's F/T stream: the simulated sensor's contact on the
// patch near its truth, a fake Net F/T's wrench giving the known point without a truth, the
// message before any sample and when the samples stop.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <thread>

#include "bioaware/devices/netft_fake_server.hpp"
#include "bioaware/runtime/ft_stream.hpp"
#include "bioaware/server/contact_view.hpp"

using namespace bioaware;
using namespace bioaware::server;

namespace {
void waitFor(const runtime::FtStream& s, std::uint64_t n) {
  for (int i = 0; i < 1000 && s.samples() < n; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}
}  // namespace

TEST(ContactView, TheSimulatedSensorsContactLiesOnThePatchNearItsTruth) {
  runtime::SimulatedFtSource src(500.0, 3, 2.0, 0.0);  // always pressed, as serve's
  runtime::FtStream stream(src, false);
  EXPECT_EQ(contactJson(0.0, stream)["status"], "no data from the F/T sensor yet");
  stream.startThread();
  int found = 0;
  for (int k = 0; k < 40; ++k) {
    waitFor(stream, std::uint64_t(k + 2) * 5);
    const Json j = contactJson(0.05 * k, stream);
    ASSERT_EQ(j["type"], "contact");
    EXPECT_EQ(j["source"], "sim");
    if (!j["contact"].get<bool>()) continue;
    ++found;
    const auto& p = j["point_mm"];
    const auto& c = j["sphere"]["centre_mm"];
    const double r = std::hypot(p[0].get<double>() - c[0].get<double>(), p[1].get<double>() - c[1].get<double>(),
                                p[2].get<double>() - c[2].get<double>());
    EXPECT_NEAR(r, j["sphere"]["radius_mm"].get<double>(), 1e-6);  // on the 10 mm sphere
    EXPECT_LT(j["error_mm"].get<double>(), 1.0);                    // noise of mN and 0.05 mN m
    EXPECT_FALSE(j["true_point_mm"].is_null());
  }
  stream.stopThread();
  EXPECT_GT(found, 35);
}

TEST(ContactView, ANetFtsWrenchGivesTheKnownPointAndNoTruth) {
  // A 1 N press with a tangential part at a known point of the default patch.
  const Eigen::Vector3d c(0.0, 0.010 * std::sin(0.5), 0.020 + 0.010 * std::cos(0.5));
  const Eigen::Vector3d f(0.2, -0.3, -1.0);
  const Eigen::Vector3d m = c.cross(f);
  devices::FakeNetFtServer server(
      [&](std::uint32_t) {
        Eigen::Matrix<double, 6, 1> w;
        w << f, m;
        return w;
      },
      1e6, 1e6);
  runtime::NetFtOptions o;
  o.netft.host = "127.0.0.1";
  o.netft.port = server.port();
  runtime::NetFtSource source(o);
  runtime::FtStream stream(source, false);
  const Json before = contactJson(0.0, stream);
  EXPECT_FALSE(before["contact"].get<bool>());
  EXPECT_TRUE(before["stale"].get<bool>());
  EXPECT_EQ(before["status"], "no data from the Net F/T yet");
  stream.startThread();
  waitFor(stream, 10);
  ASSERT_GE(stream.samples(), 10u);
  const Json j = contactJson(1.0, stream);
  ASSERT_TRUE(j["contact"].get<bool>()) << j.dump();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["point_mm"][i].get<double>(), c[i] * 1e3, 0.05);  // counts of 1 uN
  EXPECT_TRUE(j["true_point_mm"].is_null());
  EXPECT_FALSE(j.contains("error_mm"));
  EXPECT_EQ(j["source"], "netft");
  EXPECT_TRUE(j.contains("ft_sequence"));
  stream.stopThread();
  // The sensor goes quiet: the last wrench is shown as stale, its contact no longer.
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const Json stale = contactJson(2.0, stream);
  EXPECT_TRUE(stale["stale"].get<bool>());
  EXPECT_FALSE(stale["contact"].get<bool>());
}
