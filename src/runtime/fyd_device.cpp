// The simulated FYD (ch. 4): crown drive under the fig. 4.4 comparator and its guard, finger
// on the fabric, load cell, and the camera's contact area of the indenter's cap.
#include "bioaware/runtime/fyd_device.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bioaware::runtime {

using namespace bioaware::softness;

FydDevice::FydDevice(const FydModel& model, std::uint64_t seed)
    : m_(model), comparator_(m_, /*deadband=*/true), guard_(m_), rng_(seed), camera_(m_.frame_rate_hz, m_.camera_latency_s) {
  info_.name = "FYD";
  info_.kind = "fyd";
  info_.simulated = true;
  info_.controller = "crown comparator (fig. 4.4, deadband)";
  info_.finger = true;
  info_.camera = true;
  info_.cone_top_radius_m = m_.vr_top_radius_m;
  // The stiffness the crown can render: k(P) over the travel (ch. 4.1.3).
  const double k_lo = m_.stiffness.at(m_.travel_lo_m), k_hi = m_.stiffness.at(m_.travel_hi_m);
  limits_.sigma_min_N_per_m = std::min(k_lo, k_hi);
  limits_.sigma_max_N_per_m = std::max(k_lo, k_hi);
  // The cap A = 2 pi R delta holds up to the hemisphere (delta = R): the finger stops there,
  // and the largest force is the stiffest fabric's at that depth.
  limits_.finger_max_depth_m = m_.indenter_radius_m;
  limits_.force_max_N = limits_.sigma_max_N_per_m * m_.indenter_radius_m;
  limits_.reference_depth_m = 0.0;
  crown_ref_m_ = initializationCrown(m_, initialReference_N_per_m());
  crown_.position_m = crown_ref_m_;  // the session starts at its Initialization
  pot_m_ = potentiometer(m_, crown_.position_m, rng_);
}

double FydDevice::initialReference_N_per_m() const {
  // SS3 (table 4.1) when the model has it, else the middle of the range.
  for (const auto& s : m_.specimens)
    if (s.name == "SS3") return s.stiffness_N_per_m;
  return 0.5 * (limits_.sigma_min_N_per_m + limits_.sigma_max_N_per_m);
}

const char* FydDevice::refuseMode(ControlMode mode) const {
  if (mode == ControlMode::Fa)
    return "F(A) tracking is the FYD-2's: the FYD's F(A) slope is k(P)/(2 pi R), set by the stiffness (configure a stiffness)";
  if (mode == ControlMode::Manual) return "the FYD has no stretch motors: its crown follows the stiffness reference";
  return nullptr;
}

void FydDevice::configure(ControlMode mode, double reference) {
  if (mode == ControlMode::Stiffness && reference > 0.0) crown_ref_m_ = m_.stiffness.inverse(reference);  // = initializationCrown
}

const std::vector<std::string>& FydDevice::faultChannels() {
  static const std::vector<std::string> c = {"crown_position_m"};
  return c;
}

void FydDevice::setFaultPlan(const FaultPlan& plan) { faults_.emplace(plan, faultChannels(), dt_s()); }

void FydDevice::readPotentiometer(double t_s) {
  double v = potentiometer(m_, crown_.position_m, rng_);
  pot_fresh_ = true;
  if (faults_) {
    const FaultEffect e = faults_->apply(t_s, &v);
    pot_fresh_ = e.deliver;  // a missing sample leaves the last reading in the ADC register
  }
  if (pot_fresh_) pot_m_ = v;
}

void FydDevice::tick(bool running, double finger_depth_m, DeviceReading& out) {
  const double dt = dt_s();
  // The comparator on the potentiometer, behind the guard; idle, halted or fault: the motor is off.
  const int s = running && !halted_ ? comparator_.step(crown_ref_m_, pot_m_) : 0;
  drive_ = guard_.filter(s, pot_m_, pot_fresh_, dt);
  crownStep(m_, crown_, drive_, dt);
  ++ticks_;
  const double t = double(ticks_) * dt;
  readPotentiometer(t);
  const double k = m_.stiffness.at(std::clamp(crown_.position_m, m_.stiffness.x.front(), m_.stiffness.x.back()));
  const double depth = std::clamp(finger_depth_m, 0.0, m_.indenter_radius_m);
  const double force = k * depth + m_.load_cell_noise_N * unit_(rng_);  // F = k(P) delta (4.1.3)
  // The camera: the cap's area at exposure, delivered camera_latency_s later.
  if (camera_.exposureDue(t)) {
    const double a_true = 2.0 * std::numbers::pi * m_.indenter_radius_m * depth;
    camera_.expose(t, depth > 0.0 ? std::max(0.0, a_true * (1.0 + m_.area_noise * unit_(rng_))) : 0.0);
  }
  out.frame = camera_.deliver(t, area_m2_, out.frame_capture_t_s);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double pot = std::isfinite(pot_m_) ? pot_m_ : crown_ref_m_;
  const double k_meas = m_.stiffness.at(std::clamp(pot, m_.stiffness.x.front(), m_.stiffness.x.back()));
  out.t_s = t;
  out.force_N = force;
  out.force_true_N = k * depth;
  out.area_m2 = area_m2_;
  out.depth_true_m = depth;
  out.depth_est_m = std::max(0.0, force) / k_meas;  // delta = F / k(P) at the measured crown
  out.stretch_cmd_rad = out.stretch_measured_rad = out.theta1_rad = out.theta2_rad = nan;  // the FYD-2's motors
  out.stiffness_true_N_per_m = depth > 0.0 ? k : 0.0;
  out.crown_m = pot_m_;
  out.crown_ref_m = crown_ref_m_;
}

const char* FydDevice::safetyName(int code) const { return softness::toString(CrownStatus(code)); }

}  // namespace bioaware::runtime
