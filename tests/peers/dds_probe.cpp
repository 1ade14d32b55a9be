// bioaware-dds-probe: a second process built from the project's IDL that subscribes to a
// bridge and reports what it saw (the DDS tests' and the bench's subscriber, see docs/network.md).
//   listen  --domain N --duration-s S [--wait-s W] [--command JSON]... : one JSON object: per topic
//           samples, stamp rate, finite values, frame ids, increasing stamps, labels, the last
//           values; the FYD-2 states seen; the replies; the remote writers' DDS names and QoS.
//   latency --domain N --samples K : "ready", then one line per WrenchStamped taken: the
//           nanoseconds from its stamp to the take (the bench network/wrench_publish).
//   udp     --samples K : the bench's peer: "port P" (a UDP socket on 127.0.0.1), then one line
//           per datagram: the nanoseconds from the system-clock stamp in its first 8 bytes.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "bioaware/core/json.hpp"
#include "bioaware/network/bridge.hpp"
#include "bioaware/network/dds.hpp"
#include "bioaware/network/messages.hpp"

using namespace bioaware;
using namespace bioaware::network;

namespace {

/// What one topic's samples looked like.
struct TopicStats {
  std::uint64_t samples = 0;
  double first_stamp = NAN, last_stamp = NAN;
  bool finite = true, increasing = true;
  std::set<std::string> frames;
  std::vector<std::string> labels;  ///< multi-array labels / joint names of the last sample
  std::vector<double> last;         ///< the last sample's numbers
  std::vector<double> latency_s;    ///< take time minus stamp (system clock)

  void stamp(double t) {
    if (!std::isfinite(t)) finite = false;
    if (samples > 0 && !(t > last_stamp)) increasing = false;
    if (samples == 0) first_stamp = t;
    last_stamp = t;
    ++samples;
    latency_s.push_back(wallClock() - t);
  }
  void values(std::vector<double> v) {
    for (double x : v) finite = finite && std::isfinite(x);
    last = std::move(v);
  }
  Json json() const {
    Json j{{"samples", samples}, {"finite", finite}, {"increasing_stamps", increasing},
           {"frame_ids", std::vector<std::string>(frames.begin(), frames.end())}, {"labels", labels}, {"last", last}};
    j["stamp_rate_Hz"] = samples > 1 && last_stamp > first_stamp ? double(samples - 1) / (last_stamp - first_stamp) : 0.0;
    j["stamp_span_s"] = samples > 1 ? last_stamp - first_stamp : 0.0;
    if (!latency_s.empty()) {
      std::vector<double> l = latency_s;
      std::sort(l.begin(), l.end());
      j["latency_p50_s"] = l[l.size() / 2];
      j["latency_max_s"] = l.back();
    }
    return j;
  }
};

std::vector<std::string> labelsOf(const Float64MultiArrayMsg& m) {
  std::vector<std::string> out;
  for (std::uint32_t i = 0; i < m.layout.dim._length; ++i) out.emplace_back(m.layout.dim._buffer[i].label);
  return out;
}

std::vector<double> numbers(const dds_sequence_double& s) { return std::vector<double>(s._buffer, s._buffer + s._length); }

/// Every remote writer on a bioaware topic: its DDS topic and type names and QoS.
Json remoteWriters(const Participant& pp) {
  dds_guid_t own;
  dds_get_guid(pp.handle(), &own);
  const dds_entity_t r = dds_create_reader(pp.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  Json out = Json::array();
  if (r < 0) return out;
  void* samples[64] = {nullptr};
  dds_sample_info_t infos[64];
  const dds_return_t n = dds_read(r, samples, infos, 64, 64);
  for (int i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
    if (std::memcmp(&e->participant_key, &own, sizeof own) == 0) continue;
    if (std::strncmp(e->topic_name, "rt/bioaware/", 12) != 0) continue;
    dds_reliability_kind_t rel;
    dds_duration_t blocking;
    dds_history_kind_t hist;
    int32_t depth = 0;
    uint32_t nrep = 0;
    dds_data_representation_id_t* reps = nullptr;
    Json w{{"topic", e->topic_name}, {"type", e->type_name}};
    if (dds_qget_reliability(e->qos, &rel, &blocking)) w["reliability"] = rel == DDS_RELIABILITY_RELIABLE ? "reliable" : "best_effort";
    if (dds_qget_history(e->qos, &hist, &depth)) w["history"] = {hist == DDS_HISTORY_KEEP_LAST ? "keep_last" : "keep_all", depth};
    if (dds_qget_data_representation(e->qos, &nrep, &reps)) {
      Json rj = Json::array();
      for (uint32_t k = 0; k < nrep; ++k) rj.push_back(reps[k] == DDS_DATA_REPRESENTATION_XCDR1 ? "XCDR1" : "XCDR2");
      w["data_representation"] = rj;
      dds_free(reps);
    }
    out.push_back(w);
  }
  if (n > 0) dds_return_loan(r, samples, n);
  dds_delete(r);
  return out;
}

double arg(int argc, char** argv, const char* name, double fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) return std::atof(argv[i + 1]);
  return fallback;
}

int listen(int argc, char** argv) {
  const int domain = int(arg(argc, argv, "--domain", 0));
  const double duration = arg(argc, argv, "--duration-s", 2.0), wait_s = arg(argc, argv, "--wait-s", 20.0);
  std::vector<std::string> commands;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--command") == 0) commands.push_back(argv[i + 1]);

  Participant pp(domain);
  // Deep histories: a probe descheduled for a while on a loaded machine still sees every sample.
  constexpr int kDepth = 4096;
  Reader<WrenchStampedMsg> wrench(pp, kWrenchTopic, Qos::SensorData, kDepth);
  Reader<PointStampedMsg> contact(pp, kContactTopic, Qos::SensorData, kDepth);
  Reader<JointStateMsg> joints(pp, kJointStateTopic, Qos::SensorData, kDepth);
  Reader<Float64MultiArrayMsg> impedance(pp, kImpedanceTopic, Qos::SensorData, kDepth);
  Reader<Float64MultiArrayMsg> fyd2(pp, kFyd2StateTopic, Qos::SensorData, kDepth);
  Reader<StringMsg> replies(pp, kFyd2ReplyTopic, Qos::Reliable, kDepth);
  Writer<StringMsg> command(pp, kFyd2CommandTopic, Qos::Reliable);
  std::map<std::string, TopicStats> st;
  std::vector<int> states;  // FYD-2 state changes, in order
  std::vector<double> references;
  Json reply_list = Json::array();

  auto poll = [&](std::chrono::milliseconds timeout) {
    wrench.take(
        [&](const WrenchStampedMsg& m, const dds_sample_info_t&) {
          auto& s = st[kWrenchTopic];
          s.stamp(seconds(m.header.stamp));
          s.frames.insert(m.header.frame_id);
          s.values({m.wrench.force.x, m.wrench.force.y, m.wrench.force.z, m.wrench.torque.x, m.wrench.torque.y,
                    m.wrench.torque.z});
        },
        timeout);
    const auto none = std::chrono::milliseconds(0);
    contact.take(
        [&](const PointStampedMsg& m, const dds_sample_info_t&) {
          auto& s = st[kContactTopic];
          s.stamp(seconds(m.header.stamp));
          s.frames.insert(m.header.frame_id);
          s.values({m.point.x, m.point.y, m.point.z});
        },
        none);
    joints.take(
        [&](const JointStateMsg& m, const dds_sample_info_t&) {
          auto& s = st[kJointStateTopic];
          s.stamp(seconds(m.header.stamp));
          s.frames.insert(m.header.frame_id);
          s.labels.clear();
          for (std::uint32_t i = 0; i < m.name._length; ++i) s.labels.emplace_back(m.name._buffer[i]);
          std::vector<double> v = numbers(m.position);
          for (double e : numbers(m.effort)) v.push_back(e);
          s.values(v);
        },
        none);
    auto arrays = [&](Reader<Float64MultiArrayMsg>& r, const char* topic) {
      r.take(
          [&, topic](const Float64MultiArrayMsg& m, const dds_sample_info_t&) {
            auto& s = st[topic];
            s.stamp(labelled(m, "stamp_s"));
            s.labels = labelsOf(m);
            s.values(numbers(m.data));
            if (std::string(topic) == kFyd2StateTopic) {
              const int state = int(labelled(m, "state"));
              if (states.empty() || states.back() != state) states.push_back(state);
              const double ref = labelled(m, "reference_SI");
              if (references.empty() || references.back() != ref) references.push_back(ref);
            }
          },
          none);
    };
    arrays(impedance, kImpedanceTopic);
    arrays(fyd2, kFyd2StateTopic);
    replies.take([&](const StringMsg& m, const dds_sample_info_t&) { reply_list.push_back(Json::parse(m.data)); }, none);
  };

  // Discovery: until the bridge's wrench and (when commands are to go) its command reader match.
  const auto begin = std::chrono::steady_clock::now();
  auto waited = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(); };
  while (waited() < wait_s && (st[kWrenchTopic].samples == 0 || (!commands.empty() && command.matchedReaders() < 1)))
    poll(std::chrono::milliseconds(10));
  const bool found = st[kWrenchTopic].samples > 0;
  const double found_after = waited();
  st.clear();  // count from here: the window of --duration-s
  const auto window = std::chrono::steady_clock::now();
  std::size_t sent = 0;
  while (found && std::chrono::duration<double>(std::chrono::steady_clock::now() - window).count() < duration) {
    // One command every 0.5 s from 0.5 s into the window, so the states before and after show.
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - window).count();
    if (sent < commands.size() && t >= 0.5 * double(sent + 1)) {
      command.write(stringMessage(commands[sent]));
      ++sent;
    }
    poll(std::chrono::milliseconds(10));
  }
  for (int i = 0; i < 50; ++i) poll(std::chrono::milliseconds(10));  // the last replies

  Json topics = Json::object();
  for (const auto& [name, s] : st) topics[name] = s.json();
  Json out{{"found", found}, {"discovery_s", found_after}, {"topics", topics}, {"fyd2_states", states},
           {"fyd2_references", references}, {"replies", reply_list}, {"commands_sent", sent},
           {"writers", remoteWriters(pp)}};
  std::cout << out.dump() << std::endl;
  return found ? 0 : 3;
}

int latency(int argc, char** argv) {
  const int domain = int(arg(argc, argv, "--domain", 0));
  const long samples = long(arg(argc, argv, "--samples", 10000));
  Participant pp(domain);
  Reader<WrenchStampedMsg> wrench(pp, kWrenchTopic, Qos::SensorData, 64);
  std::cout << "ready" << std::endl;
  long taken = 0;
  const auto begin = std::chrono::steady_clock::now();
  while (taken < samples && std::chrono::steady_clock::now() - begin < std::chrono::seconds(120)) {
    wrench.take(
        [&](const WrenchStampedMsg& m, const dds_sample_info_t&) {
          const double now = wallClock();  // the take, on the clock the stamp was written with
          std::cout << std::llround((now - seconds(m.header.stamp)) * 1e9) << '\n' << std::flush;
          ++taken;
        },
        std::chrono::milliseconds(100));
  }
  return taken == samples ? 0 : 3;
}

int udp(int argc, char** argv) {
  const long samples = long(arg(argc, argv, "--samples", 10000));
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
    return 1;
  timeval tv{0, 100000};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::cout << "port " << ntohs(a.sin_port) << std::endl;
  long taken = 0;
  const auto begin = std::chrono::steady_clock::now();
  unsigned char buf[2048];
  while (taken < samples && std::chrono::steady_clock::now() - begin < std::chrono::seconds(120)) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n < 8) continue;
    std::int64_t stamp_ns;
    std::memcpy(&stamp_ns, buf, 8);
    const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::system_clock::now().time_since_epoch()).count();
    std::cout << (now - stamp_ns) << '\n' << std::flush;
    ++taken;
  }
  ::close(fd);
  return taken == samples ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc >= 2 && std::strcmp(argv[1], "listen") == 0) return listen(argc, argv);
    if (argc >= 2 && std::strcmp(argv[1], "latency") == 0) return latency(argc, argv);
    if (argc >= 2 && std::strcmp(argv[1], "udp") == 0) return udp(argc, argv);
    std::cerr << "usage: bioaware-dds-probe listen|latency|udp [--domain N] [...]\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bioaware-dds-probe: " << e.what() << '\n';
    return 1;
  }
}
