// The SoftHand's reading thread: closure references out, motor position and current in.
#include "bioaware/runtime/softhand_source.hpp"

#include <chrono>
#include <cmath>

#include "bioaware/core/stop.hpp"
#include "bioaware/runtime/softhand_plant.hpp"

namespace bioaware::runtime {

SoftHandSource::SoftHandSource(const QbLinkConfig& link, double rate_hz) : ring_(std::make_unique<Ring>()) {
  openQbDevice(device_, link, "softhand", "softhand");
  info_.link = link.port + " id " + std::to_string(link.id);
  info_.rate_hz = rate_hz;
}

SoftHandSource::~SoftHandSource() { stopThread(); }

const char* SoftHandSource::setClosure(double percent) {
  if (!(percent >= 0.0 && percent <= 100.0)) return "closure beyond 0..100 %";
  reference_percent_.store(percent);
  reference_pending_.store(true);
  return nullptr;
}

void SoftHandSource::startThread() {
  if (thread_.joinable()) return;
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
}

void SoftHandSource::stopThread() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void SoftHandSource::run() {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / info_.rate_hz));
  last_status_.store(device_.activate(true));
  std::array<std::int16_t, 2> held{};
  // Switched on, the firmware holds the hand where it is: that is the reference, unless one
  // was set already (then it is sent at the first period).
  if (device_.getInputs(held) == devices::QbStatus::Ok && !reference_pending_.load())
    reference_percent_.store(held[0] / kSoftHandClosedTicks * 100.0);
  auto next = clock::now();
  while (!stop_.load(std::memory_order_acquire) && !stopRequested()) {
    next += period;
    std::this_thread::sleep_until(next);
    if (clock::now() - next > std::chrono::milliseconds(100)) next = clock::now();  // fell behind: no burst
    if (reference_pending_.exchange(false)) {
      const auto ticks = static_cast<std::int16_t>(std::lround(reference_percent_.load() / 100.0 * kSoftHandClosedTicks));
      device_.setInputs(ticks, 0);
    }
    std::array<std::int16_t, 2> mA{};
    devices::QbPositions pos;
    const devices::QbStatus s = device_.getCurrentsAndMeasurements(mA, pos);
    last_status_.store(s, std::memory_order_relaxed);
    if (s != devices::QbStatus::Ok) {
      if (s == devices::QbStatus::Disconnected) sleepUnlessStopped(std::chrono::milliseconds(100));
      continue;
    }
    HandPoint p;
    p.t_s = std::chrono::duration<double>(clock::now().time_since_epoch()).count();
    p.closure_percent = pos.ticks[0] / kSoftHandClosedTicks * 100.0;
    p.reference_percent = reference_percent_.load();
    p.current_A = mA[0] * 1e-3;
    ring_->push(p);  // full: nobody reads; dropped (display only)
    samples_.fetch_add(1, std::memory_order_relaxed);
  }
  device_.activate(false);  // the session is over: the motor off
}

}  // namespace bioaware::runtime
