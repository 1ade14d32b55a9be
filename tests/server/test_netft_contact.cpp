// The Contact page fed by a real ATI Net F/T: the fake sensor's wrench through NetFtContact's
// reader thread gives the contact point of the patch; a bad host names its field.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <thread>

#include "bioaware/core/error.hpp"
#include "bioaware/devices/netft_fake_server.hpp"
#include "bioaware/server/netft_contact.hpp"

using namespace bioaware::server;

TEST(NetFtContact, DetectsTheContactOfTheFakeSensorsWrench) {
  // A 1 N press with a tangential part at a known point of the default patch (sphere of
  // 10 mm centred 20 mm above the sensor).
  const Eigen::Vector3d c(0.0, 0.010 * std::sin(0.5), 0.020 + 0.010 * std::cos(0.5));
  const Eigen::Vector3d f(0.2, -0.3, -1.0);
  const Eigen::Vector3d m = c.cross(f);
  bioaware::devices::FakeNetFtServer server(
      [&](std::uint32_t) {
        Eigen::Matrix<double, 6, 1> w;
        w << f, m;
        return w;
      },
      1e6, 1e6);
  NetFtContactOptions o;
  o.netft.host = "127.0.0.1";
  o.netft.port = server.port();
  NetFtContact source(o);
  EXPECT_FALSE(source.at(0.0)["contact"].get<bool>());  // nothing yet
  source.startThread();
  for (int i = 0; i < 200 && source.samples() < 10; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_GE(source.samples(), 10u);
  const auto j = source.at(1.0);
  source.stopThread();
  ASSERT_TRUE(j["contact"].get<bool>()) << j.dump();
  const auto& p = j["point_mm"];
  EXPECT_NEAR(p[0].get<double>(), c.x() * 1e3, 0.05);  // counts of 1 uN: exact but for quantization
  EXPECT_NEAR(p[1].get<double>(), c.y() * 1e3, 0.05);
  EXPECT_NEAR(p[2].get<double>(), c.z() * 1e3, 0.05);
  EXPECT_TRUE(j["true_point_mm"].is_null());
  EXPECT_EQ(source.describe()["simulated"], false);
}

TEST(NetFtContact, ABadHostNamesTheField) {
  NetFtContactOptions o;
  o.netft.host = "no.such.host.invalid";
  try {
    NetFtContact source(o);
    FAIL() << "a bad host was accepted";
  } catch (const bioaware::InputError& e) {
    EXPECT_EQ(e.field(), "netft.host");
  }
}
