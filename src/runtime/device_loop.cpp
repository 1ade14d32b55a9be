// The device loop: commands from the ring, the finger, one tick of the Device (its controller
// behind its safety), and one Sample per tick into the rings.
#include "bioaware/runtime/device_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/runtime/fyd2_device.hpp"

namespace bioaware::runtime {

const char* toString(LoopState s) {
  switch (s) {
    case LoopState::Idle: return "idle";
    case LoopState::Running: return "running";
    case LoopState::Fault: return "fault";
  }
  return "?";
}

const char* toString(Command::Type t) {
  switch (t) {
    case Command::Type::Start: return "start";
    case Command::Type::Stop: return "stop";
    case Command::Type::Reset: return "reset";
    case Command::Type::Configure: return "configure";
    case Command::Type::Press: return "press";
    case Command::Type::Manual: return "manual";
  }
  return "?";
}

namespace {
softness::FingerSpec fingerOf(const softness::Fyd2Model& m, const Device& d) {
  softness::FingerSpec spec = m.finger;
  spec.max_depth_m = d.limits().finger_max_depth_m;  // the device's own (the FYD's cap)
  return spec;
}
}  // namespace

DeviceLoop::DeviceLoop(const softness::Fyd2Model& model, LoopOptions options)
    : DeviceLoop(model, simulatedFyd2Device(model, options.controller, options.seed, options.render_frames), options) {}

DeviceLoop::DeviceLoop(const softness::Fyd2Model& model, std::unique_ptr<Device> device, LoopOptions options)
    : model_(model),
      options_(options),
      device_(std::move(device)),
      finger_(fingerOf(model_, *device_)),
      pairing_(device_->dt_s(), model_.fa_force_lo_N, model_.fa_force_hi_N),
      recordp_(std::make_unique<RecordRing>()),
      streamp_(std::make_unique<StreamRing>()),
      record_(*recordp_),
      stream_(*streamp_),
      period_stats_(std::make_unique<rt::PeriodStats>(std::llround(1e9 / options.rate_hz))) {
  const double period_s = 1.0 / options_.rate_hz, spin = options_.realtime.spin_s;
  // A spin of the whole period would never sleep: under SCHED_FIFO the kernel throttles such a
  // thread for 50 ms of every second (the RT budget), far worse than any wake-up delay.
  if (!(spin >= 0.0 && spin < period_s))
    throw InputError("realtime.spin_s", "must be in [0, " + showValue(period_s) + ") s (below the loop's period), got " + showValue(spin));
  reference_SI_ = device_->initialReference_N_per_m();
  manual_stretch_rad_ = limits().stretch_min_rad;
  device_->configure(ControlMode::Stiffness, reference_SI_);
}

DeviceLoop::~DeviceLoop() { stopThread(); }

const char* DeviceLoop::refuse(const Command& c) const {
  const auto within = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  const DeviceLimits& lim = limits();
  switch (c.type) {
    case Command::Type::Stop:
    case Command::Type::Reset:
      return nullptr;  // always possible
    case Command::Type::Start:
      return device_->safety() != 0 ? "safety fault latched: reset first" : nullptr;
    case Command::Type::Configure:
      if (c.mode != ControlMode::Stiffness && c.mode != ControlMode::Fa) return "configure takes stiffness or fa";
      if (const char* why = device_->refuseMode(c.mode)) return why;
      if (c.mode == ControlMode::Stiffness)
        return within(c.value_SI, lim.sigma_min_N_per_m, lim.sigma_max_N_per_m) ? nullptr : "stiffness beyond the device's range";
      return within(c.value_SI, lim.xi_min_N_per_m4, lim.xi_max_N_per_m4) ? nullptr : "F(A) coefficient beyond the device's range";
    case Command::Type::Press:
      if (!device_->info().finger) return "no simulated finger on this device: the subject presses";
      if (state_ != LoopState::Running) return "device not running: start first";
      if (!within(std::isnan(c.value_SI) ? lim.force_max_N : c.value_SI, 0.05, lim.force_max_N)) return "press force beyond the finger's range";
      if (c.count < 1 || c.count > 100) return "press count beyond 1..100";
      return nullptr;
    case Command::Type::Manual:
      if (const char* why = device_->refuseMode(ControlMode::Manual)) return why;
      return within(c.value_SI, lim.stretch_min_rad, lim.stretch_max_rad) ? nullptr : "stretch beyond the characterized range";
  }
  return "unknown command";
}

void DeviceLoop::apply(const Command& c) {
  CommandReply reply{c.id, c.type, false, "", c.mode, c.value_SI};
  if (const char* why = refuse(c)) {
    reply.reason = why;
    replies_.push(reply);
    return;
  }
  reply.accepted = true;
  switch (c.type) {
    case Command::Type::Start:
      state_ = LoopState::Running;
      device_->restart();
      break;
    case Command::Type::Stop:
      if (state_ == LoopState::Running) state_ = LoopState::Idle;
      finger_.withdraw();
      break;
    case Command::Type::Reset:
      device_->resetSafety();
      state_ = LoopState::Idle;
      break;
    case Command::Type::Configure:
      mode_ = c.mode;
      reference_SI_ = c.value_SI;
      device_->configure(mode_, reference_SI_);
      break;
    case Command::Type::Press:
      // NaN: the finger's maximum; the first press at once.
      finger_.press(std::isnan(c.value_SI) ? limits().force_max_N : c.value_SI, c.count, 0.0);
      break;
    case Command::Type::Manual:
      mode_ = ControlMode::Manual;
      manual_stretch_rad_ = c.value_SI;
      device_->configure(ControlMode::Manual, manual_stretch_rad_);
      break;
  }
  replies_.push(reply);
}

void DeviceLoop::tickOnce(double measured_period_s) {
  Command c;
  while (commands_.pop(c)) apply(c);
  const double dt = device_->dt_s();
  const double finger_depth = finger_.step(reading_.force_N, dt);
  device_->tick(state_ == LoopState::Running, finger_depth, reading_);
  const int safety = device_->safety();
  if (safety != 0 && state_ == LoopState::Running) {
    state_ = LoopState::Fault;
    finger_.withdraw();
  }
  Sample s;
  static_cast<DeviceReading&>(s) = reading_;
  s.tick = tick_;
  s.period_s = measured_period_s;
  s.state = int(state_);
  s.mode = int(mode_);
  s.safety = safety;
  s.presses = finger_.completed();
  s.reference_SI = mode_ == ControlMode::Manual ? manual_stretch_rad_ : reference_SI_;
  s.finger_depth_m = device_->info().finger ? finger_depth : std::numeric_limits<double>::quiet_NaN();
  s.pair = pairing_.update(reading_, s.pair_area_m2, s.pair_force_N);
  if (!record_.push(s)) record_dropped_.fetch_add(1, std::memory_order_relaxed);
  if (!stream_.push(s)) stream_dropped_.fetch_add(1, std::memory_order_relaxed);
  ++tick_;
  ticks_.store(tick_, std::memory_order_release);
}

rt::RealtimeReport DeviceLoop::realtimeReport() const {
  return realtime_ready_.load(std::memory_order_acquire) ? realtime_report_ : rt::RealtimeReport{};
}

void DeviceLoop::startThread() {
  if (thread_.joinable()) return;
  stop_.store(false);
  period_stats_->reset();
  realtime_ready_.store(false, std::memory_order_release);
  thread_running_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { run(); });
}

void DeviceLoop::stopThread() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  thread_running_.store(false, std::memory_order_release);
}

void DeviceLoop::run() {
  // Before the first tick: SCHED_FIFO (when permitted), memory locked, stack prefaulted, so
  // that no tick waits for the scheduler behind the I/O threads or for a page fault.
  realtime_report_ = rt::enterRealtime(options_.realtime);
  realtime_ready_.store(true, std::memory_order_release);
  rt::PeriodicClock clock(std::llround(1e9 / options_.rate_hz), std::llround(options_.realtime.spin_s * 1e9));
  rt::PeriodStats& stats = *period_stats_;
  clock.start();
  std::int64_t last = 0, first_wake = 0, window_start = 0;
  std::uint64_t window_ticks = 0;
  double window_worst = 0.0, worst = 0.0;
  bool first = true;
  // Both flags are polled once a tick (lock-free loads): a stop ends the loop within a period.
  // Nothing on this path takes a lock: commands and samples cross in SPSC rings, statistics
  // are relaxed atomics.
  while (!stop_.load(std::memory_order_acquire) && !stopRequested()) {
    std::uint64_t missed = 0;
    const std::int64_t now = clock.waitNext(missed);  // absolute deadline; overruns skipped
    if (missed > 0) stats.addMissed(missed);
    stats.recordLatency(now - clock.deadline_ns());
    const double p = (now - last) * 1e-9;
    if (first) {
      first_wake = window_start = now;
    } else {
      stats.record(now - last);
      stats.setSpan(first_wake, now);
      worst = std::max(worst, p);
      window_worst = std::max(window_worst, p);
      worst_period_s_.store(worst, std::memory_order_relaxed);
    }
    last = now;
    tickOnce(first ? 0.0 : p);
    first = false;
    ++window_ticks;
    const double w = (now - window_start) * 1e-9;
    if (w >= 1.0) {
      rate_hz_.store(double(window_ticks) / w, std::memory_order_relaxed);
      worst_recent_s_.store(window_worst, std::memory_order_relaxed);
      window_start = now;
      window_ticks = 0;
      window_worst = 0.0;
    }
  }
  device_->halt();  // the session is over: motors stopped
  if (state_ == LoopState::Running) state_ = LoopState::Idle;
  thread_running_.store(false, std::memory_order_release);
}

}  // namespace bioaware::runtime
