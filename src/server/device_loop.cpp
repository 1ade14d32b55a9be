// The device loop: commands from the ring, the finger, one tick of the Device (its controller
// behind its safety), and one Sample per tick into the rings.
#include "bioaware/server/device_loop.hpp"

#include "bioaware/core/stop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace bioaware::server {

using namespace bioaware::softness;

const char* toString(LoopState s) {
  switch (s) {
    case LoopState::idle: return "idle";
    case LoopState::running: return "running";
    case LoopState::fault: return "fault";
  }
  return "?";
}

const char* toString(ControlMode m) {
  switch (m) {
    case ControlMode::stiffness: return "stiffness";
    case ControlMode::fa: return "fa";
    case ControlMode::manual: return "manual";
  }
  return "?";
}

namespace {
std::unique_ptr<Device> simulatedFyd2(const Fyd2Model& model, const LoopOptions& o) {
  DeviceInfo info;
  info.name = "FYD-2";
  info.kind = "fyd2";
  info.simulated = true;
  info.controller = o.improved ? "improved (1 kHz)" : "thesis PI (100 Hz)";
  return std::make_unique<Fyd2Device>(model, std::make_unique<SimulatedFyd2Plant>(model, o.seed, o.render_frames),
                                      o.improved, std::move(info));
}
}  // namespace

DeviceLoop::DeviceLoop(const Fyd2Model& model, LoopOptions options)
    : DeviceLoop(model, simulatedFyd2(model, options), options) {}

DeviceLoop::DeviceLoop(const Fyd2Model& model, std::unique_ptr<Device> device, LoopOptions options)
    : model_(model),
      options_(options),
      device_(std::move(device)),
      recordp_(std::make_unique<RecordRing>()),
      streamp_(std::make_unique<StreamRing>()),
      record_(*recordp_),
      stream_(*streamp_) {
  reference_ = device_->initialReference();
  manual_stretch_ = limits().stretch_min;
  device_->configure(ControlMode::stiffness, reference_);
}

DeviceLoop::~DeviceLoop() { stopThread(); }

const char* DeviceLoop::refuse(const Command& c) const {
  const auto within = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  const DeviceLimits& lim = limits();
  switch (c.type) {
    case Command::Type::stop:
    case Command::Type::reset:
      return nullptr;  // always possible
    case Command::Type::start:
      return device_->safety() != 0 ? "safety fault latched: reset first" : nullptr;
    case Command::Type::configure:
      if (c.mode != ControlMode::stiffness && c.mode != ControlMode::fa) return "configure takes stiffness or fa";
      if (const char* why = device_->refuseMode(c.mode)) return why;
      if (c.mode == ControlMode::stiffness)
        return within(c.value, lim.sigma_min, lim.sigma_max) ? nullptr
                                                                      : "stiffness beyond the device's range";
      if (c.mode == ControlMode::fa)
        return within(c.value, lim.xi_min, lim.xi_max) ? nullptr : "F(A) coefficient beyond the device's range";
      return "configure takes stiffness or fa";
    case Command::Type::press:
      if (!device_->info().finger) return "no simulated finger on this device: the subject presses";
      if (state_ != LoopState::running) return "device not running: start first";
      if (!within(std::isnan(c.value) ? lim.force_max : c.value, 0.05, lim.force_max)) return "press force beyond the finger's range";
      if (c.count < 1 || c.count > 100) return "press count beyond 1..100";
      return nullptr;
    case Command::Type::manual:
      if (const char* why = device_->refuseMode(ControlMode::manual)) return why;
      return within(c.value, lim.stretch_min, lim.stretch_max) ? nullptr
                                                                        : "stretch beyond the characterized range";
  }
  return "unknown command";
}

void DeviceLoop::apply(const Command& c) {
  CommandReply reply{c.id, c.type, false, "", c.mode, c.value};
  if (const char* why = refuse(c)) {
    reply.reason = why;
    replies_.push(reply);
    return;
  }
  reply.accepted = true;
  switch (c.type) {
    case Command::Type::start:
      state_ = LoopState::running;
      device_->restart();
      break;
    case Command::Type::stop:
      halt();
      break;
    case Command::Type::reset:
      device_->resetSafety();
      state_ = LoopState::idle;
      break;
    case Command::Type::configure:
      mode_ = c.mode;
      reference_ = c.value;
      device_->configure(mode_, reference_);
      break;
    case Command::Type::press:
      press_force_ = std::isnan(c.value) ? limits().force_max : c.value;  // NaN: the finger's maximum
      presses_left_ = c.count;
      if (finger_phase_ == FingerPhase::rest) finger_phase_ = FingerPhase::pause, finger_timer_ = model_.pause;
      break;
    case Command::Type::manual:
      mode_ = ControlMode::manual;
      manual_stretch_ = c.value;
      device_->configure(ControlMode::manual, manual_stretch_);
      break;
  }
  replies_.push(reply);
}

void DeviceLoop::halt() {
  if (state_ == LoopState::running) state_ = LoopState::idle;
  presses_left_ = 0;
  if (finger_phase_ == FingerPhase::press || finger_phase_ == FingerPhase::hold) finger_phase_ = FingerPhase::release;
}

void DeviceLoop::fingerStep(double force, double dt) {
  const Fyd2Model& m = model_;
  switch (finger_phase_) {
    case FingerPhase::rest:
      break;
    case FingerPhase::press:
      finger_depth_ += m.finger_speed * dt;
      if (force >= press_force_ || finger_depth_ >= limits().finger_max_depth) finger_phase_ = FingerPhase::hold, finger_timer_ = 0.0;
      break;
    case FingerPhase::hold:
      if ((finger_timer_ += dt) >= m.hold) finger_phase_ = FingerPhase::release;
      break;
    case FingerPhase::release:
      finger_depth_ -= m.finger_speed * dt;
      if (finger_depth_ <= -2e-3) {
        ++presses_done_;
        finger_phase_ = presses_left_ > 0 ? FingerPhase::pause : FingerPhase::rest;
        finger_timer_ = 0.0;
      }
      break;
    case FingerPhase::pause:
      if ((finger_timer_ += dt) >= m.pause) {
        if (presses_left_ > 0) --presses_left_, finger_phase_ = FingerPhase::press;
        else finger_phase_ = FingerPhase::rest;
      }
      break;
  }
}

void DeviceLoop::tickOnce(double measured_period_s) {
  Command c;
  while (commands_.pop(c)) apply(c);
  const double dt = device_->dt();
  fingerStep(reading_.force, dt);
  device_->tick(state_ == LoopState::running, finger_depth_, reading_);
  const int safety = device_->safety();
  if (safety != 0 && state_ == LoopState::running) {
    state_ = LoopState::fault;
    presses_left_ = 0;
    if (finger_phase_ == FingerPhase::press || finger_phase_ == FingerPhase::hold) finger_phase_ = FingerPhase::release;
  }
  const DeviceReading& r = reading_;
  const long k_now = std::lround(r.t / dt);
  force_hist_[std::size_t(k_now) % force_hist_.size()] = r.force;

  Sample s;
  static_cast<DeviceReading&>(s) = r;
  s.tick = tick_;
  s.period = measured_period_s;
  s.state = int(state_);
  s.mode = int(mode_);
  s.safety = safety;
  s.presses = presses_done_;
  s.reference = mode_ == ControlMode::manual ? manual_stretch_ : reference_;
  s.finger_depth = device_->info().finger ? finger_depth_ : std::numeric_limits<double>::quiet_NaN();
  if (r.frame && r.area > 0.0) {
    const long kc = std::lround(r.frame_capture_t / dt);
    if (kc <= k_now && k_now - kc < long(force_hist_.size())) {
      const double f = force_hist_[std::size_t(kc) % force_hist_.size()];
      if (f >= model_.fa_force_lo && f <= model_.fa_force_hi) {
        s.pair = true;
        s.pair_area = r.area;
        s.pair_force = f;
      }
    }
  }
  if (!record_.push(s)) record_dropped_.fetch_add(1, std::memory_order_relaxed);
  if (!stream_.push(s)) stream_dropped_.fetch_add(1, std::memory_order_relaxed);
  ++tick_;
  ticks_.store(tick_, std::memory_order_release);
}

void DeviceLoop::startThread() {
  if (thread_.joinable()) return;
  stop_.store(false);
  thread_running_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { run(); });
}

void DeviceLoop::stopThread() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  thread_running_.store(false, std::memory_order_release);
}

void DeviceLoop::run() {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::nanoseconds(std::lround(1e9 / options_.rate_hz));
  auto next = clock::now(), last = next, window_start = next;
  std::uint64_t window_ticks = 0;
  double window_worst = 0.0, worst = 0.0;
  bool first = true, halted = false;
  while (!stop_.load(std::memory_order_acquire)) {
    // SIGINT/SIGTERM (core/stop.hpp): the motors stop at this tick, whatever the server
    // thread is doing; the loop keeps ticking idle until stopThread() drains it.
    if (!halted && stopRequested()) {
      halt();
      halted = true;
    }
    next += period;
    std::this_thread::sleep_until(next);
    const auto now = clock::now();
    const double p = std::chrono::duration<double>(now - last).count();
    last = now;
    if (!first) {
      worst = std::max(worst, p);
      window_worst = std::max(window_worst, p);
      worst_period_.store(worst, std::memory_order_relaxed);
    }
    tickOnce(first ? 0.0 : p);
    first = false;
    ++window_ticks;
    const double w = std::chrono::duration<double>(now - window_start).count();
    if (w >= 1.0) {
      rate_hz_.store(double(window_ticks) / w, std::memory_order_relaxed);
      worst_recent_.store(window_worst, std::memory_order_relaxed);
      window_start = now;
      window_ticks = 0;
      window_worst = 0.0;
    }
    // A stall longer than 100 ms (machine suspended, debugger): resynchronize instead of
    // running a burst of catch-up ticks.
    if (now - next > std::chrono::milliseconds(100)) next = now;
  }
  thread_running_.store(false, std::memory_order_release);
}

}  // namespace bioaware::server
