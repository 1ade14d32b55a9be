// The simulated FYD-2: motors and fabric (5.2), encoders, load cell, camera, fault plan.
#include "bioaware/softness/fyd2_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bioaware::softness {

Fyd2Simulator::Fyd2Simulator(const Fyd2Model& model, std::uint64_t seed, bool render_frames)
    : model_(model), render_(render_frames), rng_(seed), camera_(model.frame_rate_hz, model.camera_latency_s) {
  command_rad_ = model_.stretch_min_rad;
  truth_.theta1_rad = model_.stretch_min_rad, truth_.theta2_rad = -model_.stretch_min_rad;
  spec_.width = model_.sim_width_px, spec_.height = model_.sim_height_px;
  spec_.frame_area_mm2 = model_.frame_area_m2 * 1e6;
  spec_.noise_std = model_.camera_noise_levels;
  spec_.seed = seed * 7919 + 1;
  if (render_) {
    spec_.area_mm2 = 0.0;
    segmenter_.setBackground(syntheticBackground(spec_));
  }
  truth_.lambda_N_per_m2 = model_.lambda.at(model_.stretch_min_rad) * (1.0 + model_.plant_mismatch);
}

void Fyd2Simulator::physics(double h_s) {
  const Fyd2Model& m = model_;
  const double q = 2.0 * std::numbers::pi / double(1 << m.encoder_bits);
  const double th1_enc = std::round(truth_.theta1_rad / q) * q, th2_enc = std::round(truth_.theta2_rad / q) * q;
  // Board PD on each motor towards +-command, torque limited by the motor's speed-torque line.
  auto torque = [&](double target, double enc, double omega) {
    const double t = m.position_kp_N_m_per_rad * (target - enc) - m.position_kd_N_m_s_per_rad * omega;
    const double up = m.stall_torque_N_m * std::max(0.0, 1.0 - omega / m.no_load_speed_rad_per_s);
    const double down = m.stall_torque_N_m * std::max(0.0, 1.0 + omega / m.no_load_speed_rad_per_s);
    return std::clamp(t, -down, up);
  };
  const double tau1 = torque(command_rad_, th1_enc, truth_.omega1_rad_per_s);
  const double tau2 = torque(-command_rad_, th2_enc, truth_.omega2_rad_per_s);
  // (5.2) with the spring tension K (R(theta1 - theta2))^2 pulling the rollers together and
  // the finger's load R F sin(alpha) on both (signs of a symmetric stretch: see docs).
  const double s = std::max(0.0, m.pulley_radius_m * (truth_.theta1_rad - truth_.theta2_rad));
  const double tension = m.spring_K_N_per_m2 * s * s;
  const double alpha = fabricAngle(truth_.depth_m, m.half_length_m);     // (5.4)
  const double load = m.pulley_radius_m * (tension + truth_.force_N * std::sin(alpha));
  const double a1 = (tau1 - m.damping_N_m_s_per_rad * truth_.omega1_rad_per_s - load) / m.inertia_kg_m2;
  const double a2 = (tau2 - m.damping_N_m_s_per_rad * truth_.omega2_rad_per_s + load) / m.inertia_kg_m2;
  truth_.omega1_rad_per_s += h_s * a1, truth_.omega2_rad_per_s += h_s * a2;  // semi-implicit Euler
  truth_.theta1_rad += h_s * truth_.omega1_rad_per_s, truth_.theta2_rad += h_s * truth_.omega2_rad_per_s;
  const double stretch = 0.5 * (truth_.theta1_rad - truth_.theta2_rad);
  truth_.lambda_N_per_m2 = model_.lambda.at(stretch) * (1.0 + m.plant_mismatch);
  truth_.depth_m = std::max(0.0, finger_depth_m_);
  truth_.force_N = truth_.lambda_N_per_m2 * truth_.depth_m * truth_.depth_m + external_force_N_;  // (5.1)
  // The real area: the model (5.5) times the device's correction, one constant or table 5.1's
  // C.F. at the fabric's present stretch (areaCorrectionAt).
  truth_.area_m2 = areaCorrectionAt(m, stretch) * modelContactArea(truth_.depth_m, m.finger_radius_m, m.half_length_m);
}

void Fyd2Simulator::camera() {
  const double t = reading_.t_s;
  if (camera_.exposureDue(t)) {
    double area = 0.0;
    if (render_) {
      spec_.area_mm2 = truth_.area_m2 * 1e6;
      spec_.seed = ++frame_seed_ * 2654435761ULL;
      area = segmenter_.segment(syntheticFrame(spec_), spec_.frame_area_mm2).area_mm2 * 1e-6;
    } else {
      area = std::max(0.0, truth_.area_m2 * (1.0 + 0.01 * unit_(rng_)));
    }
    camera_.expose(t, area);
  }
  reading_.frame_ready = camera_.deliver(t, reading_.area_m2, reading_.frame_capture_t_s);
}

const Fyd2Reading& Fyd2Simulator::tick() {
  const int sub = 10;
  const double h = dt_s() / sub;
  for (int i = 0; i < sub; ++i) physics(h);
  ++ticks_;
  reading_.t_s = ticks_ * dt_s();
  const double q = 2.0 * std::numbers::pi / double(1 << model_.encoder_bits);
  reading_.stretch_measured_rad = 0.5 * (std::round(truth_.theta1_rad / q) - std::round(truth_.theta2_rad / q)) * q;
  const int every = std::max(1, int(std::lround(model_.board_rate_hz / model_.load_cell_rate_hz)));
  reading_.force_fresh = !load_cell_silent_ && ticks_ % every == 0;
  if (reading_.force_fresh) {
    const double f = truth_.force_N + model_.load_cell_noise_N * unit_(rng_);
    reading_.overrange = f >= model_.load_cell_range_N;
    reading_.force_N = std::clamp(f, 0.0, model_.load_cell_range_N);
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
  faults_.emplace(plan, faultChannels(), dt_s());
  delivered_stretch_rad_ = reading_.stretch_measured_rad;
  delivered_force_N_ = reading_.force_N;
}

void Fyd2Simulator::injectFaults() {
  // The sensors' raw values go through the plan; a load-cell sample that is not fresh keeps
  // the value it had (the plan still sees it, so that a freeze or a delay has a history).
  double v[3] = {reading_.force_N, reading_.stretch_measured_rad, reading_.area_m2};
  const FaultEffect e = faults_->apply(reading_.t_s, v);
  reading_.t_s = e.t_s;
  if (!e.deliver) {
    reading_.force_fresh = false;
    reading_.frame_ready = false;
    reading_.force_N = delivered_force_N_;
    reading_.stretch_measured_rad = delivered_stretch_rad_;
    return;
  }
  reading_.force_N = v[0];
  reading_.stretch_measured_rad = v[1];
  if (reading_.frame_ready) reading_.area_m2 = v[2];
  delivered_force_N_ = reading_.force_N;
  delivered_stretch_rad_ = reading_.stretch_measured_rad;
}


}  // namespace bioaware::softness
