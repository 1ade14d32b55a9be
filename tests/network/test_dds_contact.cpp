// The Contact page fed over DDS (serve's ft_sensor: dds): the contact detected on a published
// wrench against the known contact point, the message before any data, bad topics and domains.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "bioaware/core/error.hpp"
#include "bioaware/ftsense/contact.hpp"
#include "bioaware/network/bridge.hpp"
#include "bioaware/network/dds_contact.hpp"
#include "bioaware/network/messages.hpp"
#include "bioaware/server/contact_demo.hpp"
#include "dds_test_env.hpp"

using namespace bioaware;
using namespace bioaware::network;

TEST(DdsContact, DetectsTheContactOfThePublishedWrench) {
  test::useLoopbackDds();
  DdsContactOptions o;
  o.domain = test::kDomainContact;
  DdsContact contact(o);
  contact.startThread();
  Participant pub(test::kDomainContact);
  Writer<WrenchStampedMsg> w(pub, kWrenchTopic);
  // A press of 1.2 N along -n at a known point of the demo's patch (the default patch).
  const ftsense::Surface patch = server::ContactDemo::patch();
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  const Eigen::Vector3d c = patch.center_m + 0.010 * n;
  const ftsense::SensorWrench wr = ftsense::wrenchFromContact(patch, c, -1.2 * n, 0.0);
  Eigen::Matrix<double, 6, 1> v;
  v << wr.force_N, wr.moment_Nm;
  WrenchMessage msg("lab_ft");
  Json j;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < end) {
    w.write(msg.fill(wallClock(), v));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    j = contact.at(1.0);
    if (j["samples"].get<std::uint64_t>() > 0) break;
  }
  ASSERT_GT(j["samples"].get<std::uint64_t>(), 0u) << j.dump();
  EXPECT_EQ(j["source"], "dds");
  EXPECT_EQ(j["topic"], "/bioaware/ft/wrench");
  EXPECT_EQ(j["frame_id"], "lab_ft");
  EXPECT_EQ(j["publishers"], 1);
  EXPECT_FALSE(j["stale"].get<bool>());
  ASSERT_TRUE(j["contact"].get<bool>()) << j.dump();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["point_mm"][i].get<double>(), c[i] * 1e3, 1e-6);
  EXPECT_NEAR(j["force_N"][2].get<double>(), -1.2 * n.z(), 1e-12);
  EXPECT_TRUE(j["true_point_mm"].is_null());
  contact.stopThread();
}

TEST(DdsContact, SaysSoBeforeAnyData) {
  test::useLoopbackDds();
  DdsContactOptions o;
  o.domain = test::kDomainContactNoData;
  o.topic = "/nobody/publishes/this";
  DdsContact contact(o);
  const Json j = contact.at(0.0);
  EXPECT_FALSE(j["contact"].get<bool>());
  EXPECT_TRUE(j["stale"].get<bool>());
  EXPECT_EQ(j["samples"], 0);
  EXPECT_NE(j["status"].get<std::string>().find("/nobody/publishes/this"), std::string::npos);
  EXPECT_EQ(contact.describe()["kind"], "ft");
}

TEST(DdsContact, BadTopicOrDomainNamesTheField) {
  test::useLoopbackDds();
  DdsContactOptions o;
  o.domain = test::kDomainContactBadInput;
  o.topic = "bioaware/no/slash";
  try {
    DdsContact c(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "topic");
  }
  o.topic = "/ok";
  o.domain = 400;
  try {
    DdsContact c(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "domain");
  }
}
