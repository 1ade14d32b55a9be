// A session's F/T sensor over DDS (serve's ft_sensor: dds): a published wrench arrives as the
// sample, stamped with its header, the frame and publishers annotated; bad topics and domains.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "bioaware/core/error.hpp"
#include "bioaware/ftsense/contact.hpp"
#include "bioaware/network/bridge.hpp"
#include "bioaware/network/dds_ft_source.hpp"
#include "bioaware/network/messages.hpp"
#include "dds_test_env.hpp"

using namespace bioaware;
using namespace bioaware::network;

TEST(DdsFtSource, DeliversThePublishedWrenchWithItsStampAndFrame) {
  test::useLoopbackDds();
  DdsFtOptions o;
  o.domain = test::kDomainContact;
  DdsFtSource source(o);
  EXPECT_EQ(source.info().source, "dds");
  EXPECT_EQ(source.info().link, "DDS domain " + std::to_string(test::kDomainContact) + " /bioaware/ft/wrench");
  Participant pub(test::kDomainContact);
  Writer<WrenchStampedMsg> w(pub, kWrenchTopic);
  // A press of 1.2 N along -n at a known point of the default patch.
  const ftsense::Surface patch = runtime::SimulatedFtSource::defaultPatch();
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  const Eigen::Vector3d c = patch.center_m + 0.010 * n;
  const ftsense::SensorWrench wr = ftsense::wrenchFromContact(patch, c, -1.2 * n, 0.0);
  Eigen::Matrix<double, 6, 1> v;
  v << wr.force_N, wr.moment_Nm;
  WrenchMessage msg("lab_ft");
  runtime::FtSample s;
  bool got = false;
  const double stamp = 1.7e9 + 0.25;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!got && std::chrono::steady_clock::now() < end) {
    w.write(msg.fill(stamp, v));
    got = source.next(s) == runtime::FtRead::Ok;  // waits at most 0.1 s
  }
  ASSERT_TRUE(got);
  EXPECT_NEAR((s.wrench - v).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.stamp_s, stamp, 1e-6);  // the header's stamp
  EXPECT_FALSE(s.has_truth);
  const Json a = source.annotations();
  EXPECT_EQ(a["topic"], "/bioaware/ft/wrench");
  EXPECT_EQ(a["frame_id"], "lab_ft");
  EXPECT_EQ(a["publishers"], 1);
  // The contact on it (what the dashboard's Contact page detects) is the known point.
  ftsense::ContactOptions copts;
  copts.min_force_N = source.minForce_N();
  const ftsense::ContactResult r =
      ftsense::contact(source.patch(), ftsense::SensorWrench{s.wrench.head<3>(), s.wrench.tail<3>()}, copts);
  ASSERT_TRUE(r.contact());
  EXPECT_NEAR((r.point_m - c).norm(), 0.0, 1e-9);
}

TEST(DdsFtSource, NothingPublishedIsATimeoutAndTheDisplaySaysSo) {
  test::useLoopbackDds();
  DdsFtOptions o;
  o.domain = test::kDomainContactNoData;
  o.topic = "/nobody/publishes/this";
  DdsFtSource source(o);
  runtime::FtSample s;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(source.next(s), runtime::FtRead::Timeout);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  EXPECT_NE(source.info().no_data.find("/nobody/publishes/this"), std::string::npos);
}

TEST(DdsFtSource, BadTopicOrDomainNamesTheField) {
  test::useLoopbackDds();
  DdsFtOptions o;
  o.domain = test::kDomainContactBadInput;
  o.topic = "bioaware/no/slash";
  try {
    DdsFtSource c(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "topic");
  }
  o.topic = "/ok";
  o.domain = 400;
  try {
    DdsFtSource c(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "domain");
  }
}
