// The 1 kHz device loop: commands from the ring, the finger, the controller behind the
// safety supervisor, the simulated FYD-2, and one Sample per tick into the rings.
#include "bioaware/server/device_loop.hpp"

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

DeviceLimits deviceLimits(const Fyd2Model& m) {
  DeviceLimits l;
  l.reference_depth = m.stiffness_eval_min_depth;
  const double d = l.reference_depth;
  const double lam_lo = m.lambda.at(m.stretch_min), lam_hi = m.lambda.at(m.stretch_max);
  // Constant stiffness sigma = 2 lambda delta (5.1) attainable at the reference depth.
  l.sigma_min = 2.0 * lam_lo * d;
  l.sigma_max = 2.0 * lam_hi * d;
  // F(A) = xi A^2 with A = kappa A_mo(delta) (5.5) and F = lambda delta^2 (5.1):
  // lambda* = xi (kappa A_mo)^2 / delta^2 must lie within the characterization at some depth
  // of a press (1 mm to the finger's maximum, 0.5 mm grid).
  l.xi_min = std::numeric_limits<double>::infinity();
  l.xi_max = 0.0;
  for (double dfa = 1e-3; dfa <= m.finger_max_depth + 1e-12; dfa += 0.5e-3) {
    const double a = m.area_correction * modelContactArea(dfa, m.finger_radius, m.half_length);
    if (!(a > 0.0)) continue;
    l.xi_min = std::min(l.xi_min, lam_lo * dfa * dfa / (a * a));
    l.xi_max = std::max(l.xi_max, lam_hi * dfa * dfa / (a * a));
  }
  l.stretch_min = m.stretch_min;
  l.stretch_max = m.stretch_max;
  l.force_max = m.finger_max_force;
  return l;
}

DeviceLoop::DeviceLoop(const Fyd2Model& model, LoopOptions options)
    : model_(model),
      options_(options),
      limits_(deviceLimits(model_)),
      sim_(model_, options.seed, options.render_frames),
      safety_(model_),
      recordp_(std::make_unique<RecordRing>()),
      streamp_(std::make_unique<StreamRing>()),
      record_(*recordp_),
      stream_(*streamp_) {
  reference_ = model_.sigma_ref;
  manual_stretch_ = model_.stretch_min;
  reading_ = sim_.tick();
  request_ = cmd_ = model_.stretch_min;
  configureController();
}

DeviceLoop::~DeviceLoop() { stopThread(); }

void DeviceLoop::configureController() {
  // emplace constructs in place: no allocation, so this may run inside the loop.
  const Fyd2Model& m = model_;
  if (mode_ == ControlMode::stiffness) {
    if (options_.improved) improved_stiffness_.emplace(m, reference_, m.improved_lead, m.improved_trim_gain);
    else thesis_stiffness_.emplace(m, reference_);
  } else if (mode_ == ControlMode::fa) {
    if (options_.improved) improved_fa_.emplace(m, reference_, m.improved_lead, m.improved_kappa_gain);
    else thesis_fa_.emplace(m, reference_);
  }
  const double period = options_.improved ? 1.0 / m.improved_rate : 1.0 / m.thesis_rate;
  ctl_every_ = std::max(1, int(std::lround(period / sim_.dt())));
}

double DeviceLoop::controllerStep(const Fyd2Reading& r) {
  switch (mode_) {
    case ControlMode::stiffness:
      return options_.improved ? improved_stiffness_->step(r) : thesis_stiffness_->step(r);
    case ControlMode::fa:
      return options_.improved ? improved_fa_->step(r) : thesis_fa_->step(r);
    case ControlMode::manual:
      return manual_stretch_;
  }
  return model_.stretch_min;
}

const char* DeviceLoop::refuse(const Command& c) const {
  const auto within = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  switch (c.type) {
    case Command::Type::stop:
    case Command::Type::reset:
      return nullptr;  // always possible
    case Command::Type::start:
      return safety_.status() != SafetyStatus::ok ? "safety fault latched: reset first" : nullptr;
    case Command::Type::configure:
      if (c.mode == ControlMode::stiffness)
        return within(c.value, limits_.sigma_min, limits_.sigma_max) ? nullptr
                                                                      : "stiffness beyond the device's range";
      if (c.mode == ControlMode::fa)
        return within(c.value, limits_.xi_min, limits_.xi_max) ? nullptr : "F(A) coefficient beyond the device's range";
      return "configure takes stiffness or fa";
    case Command::Type::press:
      if (state_ != LoopState::running) return "device not running: start first";
      if (!within(std::isnan(c.value) ? limits_.force_max : c.value, 0.05, limits_.force_max)) return "press force beyond the finger's range";
      if (c.count < 1 || c.count > 100) return "press count beyond 1..100";
      return nullptr;
    case Command::Type::manual:
      return within(c.value, limits_.stretch_min, limits_.stretch_max) ? nullptr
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
      configureController();
      break;
    case Command::Type::stop:
      if (state_ == LoopState::running) state_ = LoopState::idle;
      presses_left_ = 0;
      if (finger_phase_ == FingerPhase::press || finger_phase_ == FingerPhase::hold) finger_phase_ = FingerPhase::release;
      break;
    case Command::Type::reset:
      safety_.reset();
      state_ = LoopState::idle;
      break;
    case Command::Type::configure:
      mode_ = c.mode;
      reference_ = c.value;
      configureController();
      break;
    case Command::Type::press:
      press_force_ = std::isnan(c.value) ? limits_.force_max : c.value;  // NaN: the finger's maximum
      presses_left_ = c.count;
      if (finger_phase_ == FingerPhase::rest) finger_phase_ = FingerPhase::pause, finger_timer_ = model_.pause;
      break;
    case Command::Type::manual:
      mode_ = ControlMode::manual;
      manual_stretch_ = c.value;
      break;
  }
  replies_.push(reply);
}

void DeviceLoop::fingerStep(double force, double dt) {
  const Fyd2Model& m = model_;
  switch (finger_phase_) {
    case FingerPhase::rest:
      break;
    case FingerPhase::press:
      finger_depth_ += m.finger_speed * dt;
      if (force >= press_force_ || finger_depth_ >= m.finger_max_depth) finger_phase_ = FingerPhase::hold, finger_timer_ = 0.0;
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
  const double dt = sim_.dt();
  fingerStep(reading_.force, dt);
  sim_.setFingerDepth(finger_depth_);
  if (state_ == LoopState::running) {
    if (tick_ % std::uint64_t(ctl_every_) == 0 || mode_ == ControlMode::manual) request_ = controllerStep(reading_);
  } else {
    request_ = model_.stretch_min;  // idle or fault: relax the fabric
  }
  cmd_ = safety_.filter(request_, reading_, dt);
  if (safety_.status() != SafetyStatus::ok && state_ == LoopState::running) {
    state_ = LoopState::fault;
    presses_left_ = 0;
    if (finger_phase_ == FingerPhase::press || finger_phase_ == FingerPhase::hold) finger_phase_ = FingerPhase::release;
  }
  sim_.commandStretch(cmd_);
  reading_ = sim_.tick();
  const Fyd2Truth& tr = sim_.truth();
  const long k_now = std::lround(reading_.t / dt);
  force_hist_[std::size_t(k_now) % force_hist_.size()] = reading_.force;

  Sample s;
  s.tick = tick_;
  s.t = reading_.t;
  s.period = measured_period_s;
  s.state = int(state_);
  s.mode = int(mode_);
  s.safety = int(safety_.status());
  s.presses = presses_done_;
  s.reference = mode_ == ControlMode::manual ? manual_stretch_ : reference_;
  s.finger_depth = finger_depth_;
  s.depth_true = tr.depth;
  s.depth_est = indentationFromForce(reading_.force, model_.lambda.at(reading_.stretch_measured));  // (5.3)
  s.force = reading_.force;
  s.area = reading_.area;
  s.stretch_cmd = cmd_;
  s.stretch_measured = reading_.stretch_measured;
  s.theta1 = tr.theta1;
  s.theta2 = tr.theta2;
  s.stiffness_true = tr.depth > 0.0 ? tr.stiffness() : 0.0;
  s.frame = reading_.frame_ready;
  if (reading_.frame_ready && reading_.area > 0.0) {
    const long kc = std::lround(reading_.frame_capture_t / dt);
    if (kc <= k_now && k_now - kc < long(force_hist_.size())) {
      const double f = force_hist_[std::size_t(kc) % force_hist_.size()];
      if (f >= model_.fa_force_lo && f <= model_.fa_force_hi) {
        s.pair = true;
        s.pair_area = reading_.area;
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
  bool first = true;
  while (!stop_.load(std::memory_order_acquire)) {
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
