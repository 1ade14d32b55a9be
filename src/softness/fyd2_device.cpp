// The simulated FYD-2 and its safety supervisor.
#include "bioaware/softness/fyd2_device.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bioaware::softness {

Fyd2Simulator::Fyd2Simulator(const Fyd2Model& model, std::uint64_t seed, bool render_frames)
    : model_(model), render_(render_frames), rng_(seed) {
  command_ = model_.stretch_min;
  truth_.theta1 = model_.stretch_min, truth_.theta2 = -model_.stretch_min;
  spec_.width = model_.sim_width, spec_.height = model_.sim_height;
  spec_.frame_area_mm2 = model_.frame_area * 1e6;
  spec_.noise_std = model_.camera_noise;
  spec_.seed = seed * 7919 + 1;
  if (render_) {
    spec_.area_mm2 = 0.0;
    segmenter_.setBackground(syntheticBackground(spec_));
  }
  truth_.lambda = model_.lambda.at(model_.stretch_min) * (1.0 + model_.plant_mismatch);
}

void Fyd2Simulator::commandStretch(double theta_s) { command_ = theta_s; }

void Fyd2Simulator::physics(double h) {
  const Fyd2Model& m = model_;
  const double q = 2.0 * std::numbers::pi / double(1 << m.encoder_bits);
  const double th1_enc = std::round(truth_.theta1 / q) * q, th2_enc = std::round(truth_.theta2 / q) * q;
  // Board PD on each motor towards +-command, torque limited by the motor's speed-torque line.
  auto torque = [&](double target, double enc, double omega) {
    const double t = m.position_kp * (target - enc) - m.position_kd * omega;
    const double up = m.stall_torque * std::max(0.0, 1.0 - omega / m.no_load_speed);
    const double down = m.stall_torque * std::max(0.0, 1.0 + omega / m.no_load_speed);
    return std::clamp(t, -down, up);
  };
  const double tau1 = torque(command_, th1_enc, truth_.omega1);
  const double tau2 = torque(-command_, th2_enc, truth_.omega2);
  // (5.2) with the spring tension K (R(theta1 - theta2))^2 pulling the rollers together and
  // the finger's load R F sin(alpha) on both (signs of a symmetric stretch: see docs).
  const double s = std::max(0.0, m.pulley_radius * (truth_.theta1 - truth_.theta2));
  const double tension = m.spring_K * s * s;
  const double alpha = fabricAngle(truth_.depth, m.half_length);     // (5.4)
  const double load = m.pulley_radius * (tension + truth_.force * std::sin(alpha));
  const double a1 = (tau1 - m.damping * truth_.omega1 - load) / m.inertia;
  const double a2 = (tau2 - m.damping * truth_.omega2 + load) / m.inertia;
  truth_.omega1 += h * a1, truth_.omega2 += h * a2;  // semi-implicit Euler
  truth_.theta1 += h * truth_.omega1, truth_.theta2 += h * truth_.omega2;
  const double stretch = 0.5 * (truth_.theta1 - truth_.theta2);
  truth_.lambda = model_.lambda.at(stretch) * (1.0 + m.plant_mismatch);
  truth_.depth = std::max(0.0, finger_depth_);
  truth_.force = truth_.lambda * truth_.depth * truth_.depth + external_force_;  // (5.1)
  truth_.area = m.area_correction * modelContactArea(truth_.depth, m.finger_radius, m.half_length);
}

void Fyd2Simulator::camera() {
  const double t = reading_.t;
  if (t + 1e-12 >= next_frame_t_) {
    next_frame_t_ += 1.0 / model_.frame_rate;
    double area = 0.0;
    if (render_) {
      spec_.area_mm2 = truth_.area * 1e6;
      spec_.seed = ++frame_seed_ * 2654435761ULL;
      area = segmenter_.segment(syntheticFrame(spec_), spec_.frame_area_mm2).area_mm2 * 1e-6;
    } else {
      area = std::max(0.0, truth_.area * (1.0 + 0.01 * unit_(rng_)));
    }
    if (pending_count_ < int(pending_.size())) {
      pending_[(pending_head_ + pending_count_) % pending_.size()] = {t, t + model_.camera_latency, area};
      ++pending_count_;
    }
  }
  reading_.frame_ready = false;
  if (pending_count_ > 0 && pending_[pending_head_].deliver_t <= t + 1e-12) {
    const Pending& p = pending_[pending_head_];
    reading_.frame_ready = true;
    reading_.area = p.area;
    reading_.frame_capture_t = p.capture_t;
    pending_head_ = (pending_head_ + 1) % int(pending_.size());
    --pending_count_;
  }
}

const Fyd2Reading& Fyd2Simulator::tick() {
  const int sub = 10;
  const double h = dt() / sub;
  for (int i = 0; i < sub; ++i) physics(h);
  ++ticks_;
  reading_.t = ticks_ * dt();
  const double q = 2.0 * std::numbers::pi / double(1 << model_.encoder_bits);
  reading_.stretch_measured = 0.5 * (std::round(truth_.theta1 / q) - std::round(truth_.theta2 / q)) * q;
  const int every = std::max(1, int(std::lround(model_.board_rate / model_.load_cell_rate)));
  reading_.force_fresh = !load_cell_silent_ && ticks_ % every == 0;
  if (reading_.force_fresh) {
    const double f = truth_.force + model_.load_cell_noise * unit_(rng_);
    reading_.overrange = f >= model_.load_cell_range;
    reading_.force = std::clamp(f, 0.0, model_.load_cell_range);
  }
  camera();
  if (faults_) injectFaults();
  return reading_;
}

const std::vector<std::string>& Fyd2Simulator::faultChannels() {
  static const std::vector<std::string> c = {"force_N", "stretch_rad", "area_m2"};
  return c;
}

void Fyd2Simulator::setFaultPlan(const FaultPlan& plan) {
  faults_.emplace(plan, faultChannels(), dt());
  delivered_stretch_ = reading_.stretch_measured;
  delivered_force_ = reading_.force;
}

void Fyd2Simulator::injectFaults() {
  // The sensors' raw values go through the plan; a load-cell sample that is not fresh keeps
  // the value it had (the plan still sees it, so that a freeze or a delay has a history).
  double v[3] = {reading_.force, reading_.stretch_measured, reading_.area};
  const FaultEffect e = faults_->apply(reading_.t, v);
  reading_.t = e.t_s;
  if (!e.deliver) {
    reading_.force_fresh = false;
    reading_.frame_ready = false;
    reading_.force = delivered_force_;
    reading_.stretch_measured = delivered_stretch_;
    return;
  }
  reading_.force = v[0];
  reading_.stretch_measured = v[1];
  if (reading_.frame_ready) reading_.area = v[2];
  delivered_force_ = reading_.force;
  delivered_stretch_ = reading_.stretch_measured;
}

const char* toString(SafetyStatus s) {
  switch (s) {
    case SafetyStatus::ok: return "ok";
    case SafetyStatus::overrange: return "load_cell_overrange";
    case SafetyStatus::load_cell_silent: return "load_cell_silent";
    case SafetyStatus::load_cell_frozen: return "load_cell_frozen";
    case SafetyStatus::load_cell_out_of_range: return "load_cell_out_of_range";
    case SafetyStatus::encoder_fault: return "encoder_fault";
  }
  return "unknown";
}

double SafetySupervisor::filter(double requested, const Fyd2Reading& r, double dt) {
  // Own clock: the sum of dt (a reading's time stamp may jump; see the header).
  if (!started_) {
    started_ = true;
    now_ = 0.0;
    last_force_t_ = last_change_t_ = 0.0;
    last_force_ = -1.0;
    last_cmd_ = std::isfinite(r.stretch_measured) ? std::clamp(r.stretch_measured, m_.stretch_min, m_.stretch_max)
                                                  : m_.stretch_min;
  } else if (std::isfinite(dt) && dt > 0.0) {
    now_ += dt;
  }
  const bool encoder_ok = std::isfinite(r.stretch_measured) &&
                          r.stretch_measured >= m_.stretch_min - kEncoderMargin_rad &&
                          r.stretch_measured <= m_.stretch_max + kEncoderMargin_rad;
  // A non-finite reading is no reading: it counts as silence.
  const bool sane = std::isfinite(r.force) && std::isfinite(r.stretch_measured);
  const bool fresh = r.force_fresh && sane;
  if (fresh) {
    last_force_t_ = now_;
    if (r.force != last_force_) last_change_t_ = now_, last_force_ = r.force;
  }
  const bool inside = r.force > 0.0 && r.force < m_.load_cell_range;
  if (status_ == SafetyStatus::ok) {
    SafetyStatus hold_for = SafetyStatus::ok;
    if (fresh && r.overrange) {
      status_ = SafetyStatus::overrange;
    } else if (!encoder_ok) {
      hold_for = SafetyStatus::encoder_fault;
    } else if (fresh && (r.force < -kForceMargin * m_.load_cell_range || r.force > m_.load_cell_range)) {
      hold_for = SafetyStatus::load_cell_out_of_range;
    } else if (now_ - last_force_t_ > m_.silent_timeout) {
      hold_for = SafetyStatus::load_cell_silent;
    } else if (fresh && inside && m_.load_cell_noise > 0.0 && now_ - last_change_t_ > m_.silent_timeout) {
      hold_for = SafetyStatus::load_cell_frozen;
    }
    if (hold_for != SafetyStatus::ok) {
      status_ = hold_for;
      hold_ = encoder_ok ? std::clamp(r.stretch_measured, m_.stretch_min, m_.stretch_max) : last_cmd_;
    }
  }
  double target = requested;
  if (!std::isfinite(target)) target = last_cmd_;
  if (status_ == SafetyStatus::overrange) target = m_.stretch_min;  // relax the fabric
  if (status_ != SafetyStatus::ok && status_ != SafetyStatus::overrange) target = hold_;  // hold still
  target = std::clamp(target, m_.stretch_min, m_.stretch_max);
  if (status_ == SafetyStatus::ok) {
    const double step = m_.max_stretch_rate * dt;
    target = std::clamp(target, last_cmd_ - step, last_cmd_ + step);
  }
  last_cmd_ = target;
  return target;
}

}  // namespace bioaware::softness
