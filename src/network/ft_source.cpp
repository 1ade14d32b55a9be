// The F/T sources: the simulated sensor paced to absolute deadlines, the Net F/T read as its
// records arrive; both stamp each sample with the system clock.
#include "bioaware/network/ft_source.hpp"

#include <cmath>
#include <thread>

#include "bioaware/core/error.hpp"
#include "bioaware/network/messages.hpp"

namespace bioaware::network {

SimulatedFtSource::SimulatedFtSource(double rate_hz, std::uint64_t seed, double press_s, double release_s)
    : demo_(seed), patch_(server::ContactDemo::patch()), rate_hz_(rate_hz), press_s_(press_s), release_s_(release_s) {
  if (!(rate_hz >= 10.0 && rate_hz <= 10000.0))
    throw InputError("rate_hz", "the simulated F/T sensor runs at 10..10000 Hz, got " + showValue(rate_hz));
  if (!(press_s > 0.0) || !(release_s >= 0.0))
    throw InputError("press_s", "press > 0 s and release >= 0 s, got " + showValue(press_s) + ", " + showValue(release_s));
  start_ = next_ = std::chrono::steady_clock::now();
}

FtRead SimulatedFtSource::next(FtSample& out) {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / rate_hz_));
  std::this_thread::sleep_until(next_);
  const double t = std::chrono::duration<double>(next_ - start_).count();
  next_ += period;
  if (clock::now() - next_ > std::chrono::milliseconds(100)) next_ = clock::now();  // fell behind: no burst
  const double cycle = std::fmod(t, press_s_ + release_s_);
  const ftsense::SensorWrench w = demo_.measure(t, cycle < press_s_ ? 1.0 : 0.0, nullptr);
  out.wrench << w.force_N, w.moment_Nm;
  out.stamp = wallClock();
  out.sequence = index_++;
  out.status = 0;
  return FtRead::Ok;
}

Json SimulatedFtSource::describe() const {
  return Json{{"name", "F/T sensor"}, {"kind", "ft"}, {"simulated", true}, {"link", ""},
              {"rate_Hz", rate_hz_}, {"frame_id", frame_}};
}

NetFtSource::NetFtSource(const server::NetFtContactOptions& options) : options_(options) {
  try {
    stream_ = std::make_unique<devices::NetFtStream>(options_.netft, options_.bias);
  } catch (const InputError& e) {
    throw InputError("netft.host", e.what());
  }
  patch_ = ftsense::Surface::sphere(options_.sphere_radius_m, options_.sphere_centre_m);
  stream_->start();
}

FtRead NetFtSource::next(FtSample& out) {
  devices::NetFtSample s;
  if (stream_->read(s) != devices::ReadStatus::Ok) return FtRead::Timeout;
  out.stamp = wallClock();  // RDT records carry no time: the time of arrival
  out.wrench = s.wrench;
  out.sequence = s.ft_sequence;
  out.status = s.status;
  return FtRead::Ok;
}

Json NetFtSource::describe() const {
  return Json{{"name", "ATI Net F/T"}, {"kind", "ft"}, {"simulated", false},
              {"link", options_.netft.host + ":" + std::to_string(options_.netft.port)}, {"frame_id", frame_}};
}

}  // namespace bioaware::network
