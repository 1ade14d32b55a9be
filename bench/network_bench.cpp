// network/wrench_publish: the latency of one F/T sample from its stamp to the subscriber's take,
// across processes on loopback (the bridge's path: WrenchStamped on Cyclone DDS), against a
// bare UDP datagram of the same size between the same two processes; p50/p99 over 10 000.
#include "paired.hpp"

#ifdef BIOAWARE_HAVE_NETWORK
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "bioaware/network/bridge.hpp"
#include "bioaware/network/dds.hpp"
#include "bioaware/network/messages.hpp"

extern char** environ;

namespace bioaware::bench {
namespace {

constexpr int kSamples = 10000;
constexpr int kDomain = 100;  // the bench's own DDS domain (tests use 11..89)

/// bioaware-dds-probe beside this binary, its stdout read line by line.
class Probe {
 public:
  explicit Probe(std::vector<std::string> args) {
    const auto exe = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "bioaware-dds-probe";
    args.insert(args.begin(), exe.string());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
    posix_spawn_file_actions_addclose(&fa, fds[0]);
    if (posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
    ::close(fds[1]);
    fd_ = fds[0];
  }
  ~Probe() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) ::close(fd_);
  }
  bool ok() const { return pid_ > 0 && fd_ >= 0; }
  /// The next line, waiting at most `timeout`; false on timeout or end.
  bool line(std::string& out, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      const auto nl = buf_.find('\n');
      if (nl != std::string::npos) {
        out = buf_.substr(0, nl);
        buf_.erase(0, nl + 1);
        return true;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      if (left.count() <= 0) return false;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, int(left.count())) <= 0) return false;
      char chunk[4096];
      const ssize_t n = ::read(fd_, chunk, sizeof chunk);
      if (n <= 0) return false;
      buf_.append(chunk, std::size_t(n));
    }
  }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string buf_;
};

void loopbackConfig() {
  const std::string uri = "file://" + std::string(BIOAWARE_SOURCE_DIR) + "/tests/network/cyclonedds-loopback.xml";
  setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  setenv("BIOAWARE_DDS_TAG", ("bench-" + std::to_string(::getpid())).c_str(), 1);
}

/// p50, p99 [us] and the count, as counters of the run.
void report(benchmark::State& state, std::vector<double> latency_s, int resent) {
  if (latency_s.empty()) return;
  std::sort(latency_s.begin(), latency_s.end());
  auto at = [&](double q) { return latency_s[std::min(latency_s.size() - 1, std::size_t(q * double(latency_s.size())))]; };
  state.counters["p50_us"] = at(0.50) * 1e6;
  state.counters["p99_us"] = at(0.99) * 1e6;
  state.counters["max_us"] = latency_s.back() * 1e6;
  state.counters["samples"] = double(latency_s.size());
  state.counters["resent"] = resent;
}

/// Sends with `send()` until the probe reports a take (a best-effort sample may be lost, and the
/// first ones go before discovery is complete); the latency [s], or -1.
template <class Send>
double oneSample(Probe& probe, Send send, int& resent, std::chrono::milliseconds wait) {
  std::string l;
  for (int attempt = 0; attempt < 50; ++attempt) {
    send();
    if (probe.line(l, wait)) return std::atof(l.c_str()) * 1e-9;
    ++resent;
  }
  return -1.0;
}

/// Times one sample per iteration, each the probe's take of it, once a first one went through
/// (discovery both ways before the clock starts).
template <class Send>
void timeSamples(benchmark::State& state, Probe& probe, Send send) {
  int resent = 0;
  if (oneSample(probe, send, resent, std::chrono::milliseconds(400)) < 0) {
    state.SkipWithError("the probe never received a sample");
    return;
  }
  resent = 0;
  std::vector<double> latency;
  latency.reserve(kSamples);
  for (auto _ : state) {
    const double s = oneSample(probe, send, resent, std::chrono::milliseconds(200));
    if (s < 0) {
      state.SkipWithError("samples lost");
      break;
    }
    state.SetIterationTime(s);
    latency.push_back(s);
  }
  report(state, latency, resent);
}

void oursDds(benchmark::State& state) {
  loopbackConfig();
  Probe probe({"latency", "--domain", std::to_string(kDomain), "--samples", std::to_string(2 * kSamples)});
  std::string l;
  if (!probe.ok() || !probe.line(l, std::chrono::seconds(30)) || l != "ready") {
    state.SkipWithError("bioaware-dds-probe did not start (is it built beside bioaware-bench?)");
    return;
  }
  network::Participant pp(kDomain);
  network::Writer<network::WrenchStampedMsg> writer(pp, network::kWrenchTopic);
  network::WrenchMessage msg("ft_sensor");
  Eigen::Matrix<double, 6, 1> w;
  w << 0.3, -0.2, -2.5, 0.004, 0.003, 2e-4;
  timeSamples(state, probe, [&] { writer.write(msg.fill(network::wallClock(), w)); });
}

void peerUdp(benchmark::State& state) {
  Probe probe({"udp", "--samples", std::to_string(2 * kSamples)});
  std::string l;
  if (!probe.ok() || !probe.line(l, std::chrono::seconds(30)) || l.rfind("port ", 0) != 0) {
    state.SkipWithError("bioaware-dds-probe udp did not start");
    return;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  to.sin_port = htons(std::uint16_t(std::atoi(l.c_str() + 5)));
  // The WrenchStamped payload's size: 4 (encapsulation) + 8 (stamp) + 14 (frame id) + 2 (pad) + 48.
  unsigned char datagram[76] = {0};
  auto send = [&] {
    const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::system_clock::now().time_since_epoch()).count();
    std::memcpy(datagram, &now, 8);
    ::sendto(fd, datagram, sizeof datagram, 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
  };
  timeSamples(state, probe, send);
  ::close(fd);
}

}  // namespace

void registerNetwork() {
  PairedBenchmark p{"network/wrench_publish", "UDP datagram on loopback (same size, same two processes)",
                    oursDds, peerUdp, {}};
  p.iterations = kSamples;
  p.manual_time = true;
  add(std::move(p));
}

}  // namespace bioaware::bench

#else
namespace bioaware::bench {
void registerNetwork() {}
}  // namespace bioaware::bench
#endif
