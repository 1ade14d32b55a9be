// The bridge's ROS 2 messages: stamps, the fields of each message against the SI inputs, the
// labelled arrays' layout, and no allocation when a message is filled per sample.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "alloc_count.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/network/bridge.hpp"
#include "bioaware/network/messages.hpp"

using namespace bioaware;
using namespace bioaware::network;

TEST(RosTime, SplitsSecondsAndNanoseconds) {
  const TimeMsg t = rosTime(1700000000.25);
  EXPECT_EQ(t.sec, 1700000000);
  EXPECT_EQ(t.nanosec, 250000000u);
  EXPECT_NEAR(seconds(t), 1700000000.25, 1e-6);
  const TimeMsg neg = rosTime(-1.5);  // before the epoch: sec floors, nanosec stays positive
  EXPECT_EQ(neg.sec, -2);
  EXPECT_EQ(neg.nanosec, 500000000u);
  const TimeMsg up = rosTime(41.9999999999);  // rounds to the next second, never nanosec = 1e9
  EXPECT_EQ(up.sec, 42);
  EXPECT_EQ(up.nanosec, 0u);
  const TimeMsg bad = rosTime(NAN);
  EXPECT_EQ(bad.sec, 0);
  EXPECT_EQ(bad.nanosec, 0u);
  EXPECT_GT(wallClock(), 1.6e9);  // the system clock: POSIX seconds, as ROS 2 stamps
}

TEST(Messages, WrenchAndPointCarryStampFrameAndValues) {
  WrenchMessage w("ft_sensor");
  Eigen::Matrix<double, 6, 1> v;
  v << 1, -2, 3, 0.1, -0.2, 0.3;
  const WrenchStampedMsg& m = w.fill(12.5, v);
  EXPECT_STREQ(m.header.frame_id, "ft_sensor");
  EXPECT_EQ(m.header.stamp.sec, 12);
  EXPECT_EQ(m.header.stamp.nanosec, 500000000u);
  EXPECT_EQ(m.wrench.force.y, -2.0);
  EXPECT_EQ(m.wrench.torque.z, 0.3);
  PointMessage p("ft_sensor");
  const PointStampedMsg& pm = p.fill(3.0, Eigen::Vector3d(0.001, 0.002, 0.03));
  EXPECT_STREQ(pm.header.frame_id, "ft_sensor");
  EXPECT_EQ(pm.point.z, 0.03);
}

TEST(Messages, JointStateHasNamesPositionsEffortsAndNoVelocity) {
  JointStateMessage j("vsa", vsaJointNames());
  const double q[3] = {0.1, 0.2, 0.3}, tau[3] = {1.0, 2.0, 3.0};
  const JointStateMsg& m = j.fill(1.0, q, tau);
  ASSERT_EQ(m.name._length, 3u);
  EXPECT_STREQ(m.name._buffer[0], "vsa_link");
  EXPECT_STREQ(m.name._buffer[2], "vsa_motor2");
  ASSERT_EQ(m.position._length, 3u);
  EXPECT_EQ(m.position._buffer[1], 0.2);
  EXPECT_EQ(m.velocity._length, 0u);
  EXPECT_EQ(m.effort._buffer[2], 3.0);
  EXPECT_FALSE(m.name._release);
  EXPECT_FALSE(m.position._release);
  EXPECT_THROW(JointStateMessage("x", {}), InputError);
}

TEST(Messages, LabelledArrayHasOneDimensionPerValue) {
  LabelledArrayMessage a(impedanceLabels());
  std::vector<double> v(impedanceLabels().size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = double(i) * 1.5;
  const Float64MultiArrayMsg& m = a.fill(v.data());
  ASSERT_EQ(m.layout.dim._length, impedanceLabels().size());
  ASSERT_EQ(m.data._length, impedanceLabels().size());
  EXPECT_EQ(m.layout.data_offset, 0u);
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_STREQ(m.layout.dim._buffer[i].label, impedanceLabels()[i].c_str());
    EXPECT_EQ(m.layout.dim._buffer[i].size, 1u);
    EXPECT_EQ(m.layout.dim._buffer[i].stride, 1u);
    EXPECT_EQ(labelled(m, impedanceLabels()[i].c_str()), v[i]);
  }
  EXPECT_TRUE(std::isnan(labelled(m, "no_such_label")));
  EXPECT_THROW(LabelledArrayMessage({}), InputError);
}

TEST(Messages, FillingAllocatesNothing) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  WrenchMessage w("ft_sensor");
  PointMessage p("ft_sensor");
  JointStateMessage j("vsa", vsaJointNames());
  LabelledArrayMessage a(fyd2StateLabels());
  const Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Ones();
  std::vector<double> values(fyd2StateLabels().size(), 1.0);
  const double q[3] = {0, 0, 0};
  const long n = test::countAllocations([&] {
    for (int k = 0; k < 100; ++k) {
      w.fill(k, v);
      p.fill(k, Eigen::Vector3d::Ones());
      j.fill(k, q, q);
      a.fill(values.data());
    }
  });
  EXPECT_EQ(n, 0);
}
