// DDS on the loopback configuration: our types' DDS names (rmw_cyclonedds's), the QoS of ROS 2's
// profiles as the writers carry them, the XCDR1 bytes against a hand-written CDR encoder, and
// samples going through a writer and a reader unchanged.
#include <gtest/gtest.h>

#include <dds/ddsi/ddsi_serdata.h>

#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "bioaware/network/bridge.hpp"
#include "bioaware/network/dds.hpp"
#include "bioaware/network/messages.hpp"
#include "dds_test_env.hpp"

using namespace bioaware;
using namespace bioaware::network;

namespace {

/// Waits (up to 20 s on a loaded machine) until `ok()`; false on timeout.
template <class F>
bool eventually(F ok) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < end) {
    if (ok()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// XCDR1 little endian (OMG DDS-XTypes 1.3, 7.4.1: "PLAIN_CDR"): each primitive aligned to its
/// size, counted from the end of the 4-byte encapsulation header.
class Cdr {
 public:
  Cdr() : bytes_{0x00, 0x01, 0x00, 0x00} {}  // CDR_LE, options 0
  template <class T>
  void put(T v) {
    while ((bytes_.size() - 4) % sizeof(T)) bytes_.push_back(0);
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void str(const std::string& s) {
    put(std::uint32_t(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
  }
  const std::vector<unsigned char>& bytes() const { return bytes_; }

 private:
  std::vector<unsigned char> bytes_;
};

/// The serialized form of the next sample a reader takes, as the writer put it on the wire.
std::vector<unsigned char> takeSerialized(dds_entity_t reader) {
  std::vector<unsigned char> out;
  eventually([&] {
    struct ddsi_serdata* sd = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(reader, &sd, 1, &info, DDS_ANY_STATE) != 1) return false;
    out.resize(ddsi_serdata_size(sd));
    ddsi_serdata_to_ser(sd, 0, out.size(), out.data());
    ddsi_serdata_unref(sd);
    return true;
  });
  return out;
}

dds_entity_t rawReader(const Participant& p, const dds_topic_descriptor_t* d, const char* topic) {
  const dds_entity_t t = dds_create_topic(p.handle(), d, topic, nullptr, nullptr);
  return dds_create_reader(p.handle(), t, nullptr, nullptr);
}

}  // namespace

TEST(DdsTypes, NamesAreRmwCycloneddsNames) {
  EXPECT_STREQ(RosType<WrenchStampedMsg>::descriptor()->m_typename, "geometry_msgs::msg::dds_::WrenchStamped_");
  EXPECT_STREQ(RosType<PointStampedMsg>::descriptor()->m_typename, "geometry_msgs::msg::dds_::PointStamped_");
  EXPECT_STREQ(RosType<JointStateMsg>::descriptor()->m_typename, "sensor_msgs::msg::dds_::JointState_");
  EXPECT_STREQ(RosType<Float64MultiArrayMsg>::descriptor()->m_typename, "std_msgs::msg::dds_::Float64MultiArray_");
  EXPECT_STREQ(RosType<StringMsg>::descriptor()->m_typename, "std_msgs::msg::dds_::String_");
  EXPECT_STREQ(RosType<WrenchStampedMsg>::ros_name, "geometry_msgs/msg/WrenchStamped");
  // Key-less, as every ROS 2 message.
  EXPECT_EQ(RosType<WrenchStampedMsg>::descriptor()->m_nkeys, 0u);
  EXPECT_EQ(RosType<JointStateMsg>::descriptor()->m_nkeys, 0u);
}

/// The QoS an entity carries: reliability, history depth, durability, data representations.
struct QosSeen {
  dds_reliability_kind_t reliability{};
  dds_history_kind_t history{};
  int depth = 0;
  dds_durability_kind_t durability{};
  std::vector<dds_data_representation_id_t> representations;
};
QosSeen qosOf(dds_entity_t e) {
  dds_qos_t* q = dds_create_qos();
  EXPECT_EQ(dds_get_qos(e, q), DDS_RETCODE_OK);
  QosSeen s;
  dds_duration_t blocking;
  EXPECT_TRUE(dds_qget_reliability(q, &s.reliability, &blocking));
  EXPECT_TRUE(dds_qget_history(q, &s.history, &s.depth));
  EXPECT_TRUE(dds_qget_durability(q, &s.durability));
  uint32_t n = 0;
  dds_data_representation_id_t* reps = nullptr;
  EXPECT_TRUE(dds_qget_data_representation(q, &n, &reps));
  s.representations.assign(reps, reps + n);
  dds_free(reps);
  dds_delete_qos(q);
  return s;
}

TEST(Dds, EndpointsCarryRos2SensorDataAndReliableQos) {
  test::useLoopbackDds();
  Participant p(test::kDomainQos);
  Writer<WrenchStampedMsg> sensor(p, kWrenchTopic);
  Reader<WrenchStampedMsg> sensor_r(p, kWrenchTopic);
  Writer<StringMsg> reliable(p, kFyd2ReplyTopic, Qos::Reliable);
  for (dds_entity_t e : {sensor.handle(), sensor_r.handle()}) {
    const QosSeen q = qosOf(e);
    EXPECT_EQ(q.reliability, DDS_RELIABILITY_BEST_EFFORT);  // rmw_qos_profile_sensor_data
    EXPECT_EQ(q.history, DDS_HISTORY_KEEP_LAST);
    EXPECT_EQ(q.depth, 5);
    EXPECT_EQ(q.durability, DDS_DURABILITY_VOLATILE);
    ASSERT_EQ(q.representations.size(), 1u);
    EXPECT_EQ(q.representations[0], DDS_DATA_REPRESENTATION_XCDR1);  // as ROS 2 Humble's rmw_cyclonedds
  }
  const QosSeen r = qosOf(reliable.handle());
  EXPECT_EQ(r.reliability, DDS_RELIABILITY_RELIABLE);  // rmw_qos_profile_default
  EXPECT_EQ(r.depth, 10);
  // The DDS topic is the ROS 2 name behind rt/.
  char name[64];
  ASSERT_GT(dds_get_name(dds_get_topic(sensor.handle()), name, sizeof name), 0);
  EXPECT_STREQ(name, "rt/bioaware/ft/wrench");
}

TEST(Dds, WrenchesGoThroughUnchanged) {
  test::useLoopbackDds();
  Participant pub(test::kDomainRoundTrip), sub(test::kDomainRoundTrip);
  Writer<WrenchStampedMsg> w(pub, kWrenchTopic);
  Reader<WrenchStampedMsg> r(sub, kWrenchTopic);
  ASSERT_TRUE(eventually([&] { return w.matchedReaders() >= 1 && r.matchedWriters() >= 1; }));
  WrenchMessage msg("ft_sensor");
  int received = 0;
  for (int k = 0; k < 20; ++k) {
    Eigen::Matrix<double, 6, 1> v;
    v << k, -k, 0.5 * k, 1e-3 * k, -2e-3 * k, 3e-3 * k;
    ASSERT_TRUE(w.write(msg.fill(1000.0 + k * 0.002, v)));
    bool got = false;
    eventually([&] {
      r.take(
          [&](const WrenchStampedMsg& m, const dds_sample_info_t&) {
            EXPECT_STREQ(m.header.frame_id, "ft_sensor");
            EXPECT_NEAR(seconds(m.header.stamp), 1000.0 + k * 0.002, 1e-9);
            EXPECT_EQ(m.wrench.force.x, double(k));
            EXPECT_EQ(m.wrench.force.y, double(-k));
            EXPECT_EQ(m.wrench.torque.z, 3e-3 * k);
            got = true;
            ++received;
          },
          std::chrono::milliseconds(10));
      return got;
    });
  }
  EXPECT_EQ(received, 20);
  EXPECT_EQ(w.written(), 20u);
  EXPECT_EQ(w.failed(), 0u);
}

TEST(Dds, LabelledArraysAndJointStatesGoThroughUnchanged) {
  test::useLoopbackDds();
  Participant pub(test::kDomainArrays), sub(test::kDomainArrays);
  Writer<Float64MultiArrayMsg> w(pub, kImpedanceTopic);
  Reader<Float64MultiArrayMsg> r(sub, kImpedanceTopic);
  Writer<JointStateMsg> jw(pub, kJointStateTopic);
  Reader<JointStateMsg> jr(sub, kJointStateTopic);
  ASSERT_TRUE(eventually([&] { return w.matchedReaders() >= 1 && jw.matchedReaders() >= 1; }));
  LabelledArrayMessage a(impedanceLabels());
  const double v[7] = {5.0, 1.1, 0.02, 0.003, 1.2, 0.021, 0.0031};
  JointStateMessage j("vsa", vsaJointNames());
  const double q[3] = {0.1, 0.2, 0.3}, tau[3] = {-1.0, 2.0, -3.0};
  std::vector<std::string> labels;
  std::vector<double> data;
  std::vector<std::string> names;
  ASSERT_TRUE(eventually([&] {
    w.write(a.fill(v));
    jw.write(j.fill(7.0, q, tau));
    r.take(
        [&](const Float64MultiArrayMsg& m, const dds_sample_info_t&) {
          labels.clear();
          for (std::uint32_t i = 0; i < m.layout.dim._length; ++i) labels.emplace_back(m.layout.dim._buffer[i].label);
          data.assign(m.data._buffer, m.data._buffer + m.data._length);
        },
        std::chrono::milliseconds(10));
    jr.take(
        [&](const JointStateMsg& m, const dds_sample_info_t&) {
          names.clear();
          for (std::uint32_t i = 0; i < m.name._length; ++i) names.emplace_back(m.name._buffer[i]);
          EXPECT_EQ(m.effort._buffer[2], -3.0);
          EXPECT_EQ(m.velocity._length, 0u);
        },
        std::chrono::milliseconds(10));
    return !data.empty() && !names.empty();
  }));
  EXPECT_EQ(labels, impedanceLabels());
  EXPECT_EQ(data, std::vector<double>(v, v + 7));
  EXPECT_EQ(names, vsaJointNames());
}

TEST(Dds, CommandsGoReliablyBothWays) {
  test::useLoopbackDds();
  Participant a(test::kDomainReliable), b(test::kDomainReliable);
  Writer<StringMsg> w(a, kFyd2CommandTopic, Qos::Reliable);
  Reader<StringMsg> r(b, kFyd2CommandTopic, Qos::Reliable);
  ASSERT_TRUE(eventually([&] { return w.matchedReaders() >= 1 && r.matchedWriters() >= 1; }));
  std::vector<std::string> got;
  for (int i = 0; i < 8; ++i) w.write(stringMessage("{\"type\":\"ping\",\"id\":" + std::to_string(i) + "}"));
  ASSERT_TRUE(eventually([&] {
    r.take([&](const StringMsg& m, const dds_sample_info_t&) { got.emplace_back(m.data); }, std::chrono::milliseconds(10));
    return got.size() >= 8;
  }));
  EXPECT_EQ(got.front(), "{\"type\":\"ping\",\"id\":0}");
  EXPECT_EQ(got.back(), "{\"type\":\"ping\",\"id\":7}");
}

// What a ROS 2 subscriber receives: the XCDR1 bytes of the writer, against our own encoder
// of the message definitions (field order, alignment, string lengths with their NUL).
TEST(Dds, WireBytesArePlainCdrOfTheRos2Definitions) {
  test::useLoopbackDds();
  Participant p(test::kDomainWireBytes), sub(test::kDomainWireBytes);
  Writer<WrenchStampedMsg> w(p, kWrenchTopic);
  // Plain DDS readers with default QoS: a non-ROS subscriber of the same topics.
  const dds_entity_t raw = rawReader(sub, RosType<WrenchStampedMsg>::descriptor(), "rt/bioaware/ft/wrench");
  ASSERT_GT(raw, 0);
  Writer<Float64MultiArrayMsg> aw(p, kImpedanceTopic);
  const dds_entity_t raw_a = rawReader(sub, RosType<Float64MultiArrayMsg>::descriptor(), "rt/bioaware/vsa/impedance");
  ASSERT_GT(raw_a, 0);
  ASSERT_TRUE(eventually([&] { return w.matchedReaders() >= 1 && aw.matchedReaders() >= 1; }));

  WrenchMessage msg("ft_sensor");
  Eigen::Matrix<double, 6, 1> v;
  v << 1.5, -2.25, 3.0, 0.125, -0.5, 0.75;
  w.write(msg.fill(1700000000.5, v));
  Cdr cdr;
  cdr.put(std::int32_t(1700000000));  // header.stamp.sec
  cdr.put(std::uint32_t(500000000));  // header.stamp.nanosec
  cdr.str("ft_sensor");               // header.frame_id
  for (int i = 0; i < 6; ++i) cdr.put(v[i]);  // wrench.force xyz, wrench.torque xyz
  EXPECT_EQ(takeSerialized(raw), cdr.bytes());

  const std::vector<std::string> labels = {"stamp_s", "k_Nm_per_rad"};
  LabelledArrayMessage a(labels);
  const double values[2] = {12.0, -0.5};
  aw.write(a.fill(values));
  Cdr c2;
  c2.put(std::uint32_t(2));  // layout.dim: sequence length
  for (const auto& l : labels) {
    c2.str(l);                 // dim[i].label
    c2.put(std::uint32_t(1));  // dim[i].size
    c2.put(std::uint32_t(1));  // dim[i].stride
  }
  c2.put(std::uint32_t(0));  // layout.data_offset
  c2.put(std::uint32_t(2));  // data: sequence length
  for (double x : values) c2.put(x);
  EXPECT_EQ(takeSerialized(raw_a), c2.bytes());
}
