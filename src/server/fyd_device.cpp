// The simulated FYD (ch. 4): crown drive under the fig. 4.4 comparator, finger on the fabric,
// load cell, and the camera's contact area of the indenter's cap.
#include "bioaware/server/fyd_device.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bioaware::server {

using namespace bioaware::softness;

FydDevice::FydDevice(const FydModel& model, std::uint64_t seed)
    : m_(model), comparator_(m_, /*deadband=*/true), guard_(m_), rng_(seed) {
  info_.name = "FYD";
  info_.kind = "fyd";
  info_.simulated = true;
  info_.controller = "crown comparator (fig. 4.4, deadband)";
  info_.finger = true;
  info_.camera = true;
  info_.cone_top_radius = m_.vr_top_radius;
  // The stiffness the crown can render: k(P) over the travel (ch. 4.1.3).
  const Limits k = fydStiffnessRange(m_);
  limits_.sigma_min = k.lo;
  limits_.sigma_max = k.hi;
  // The cap A = 2 pi R delta holds up to the hemisphere (delta = R): the finger stops there,
  // and the largest force is the stiffest fabric's at that depth.
  limits_.finger_max_depth = m_.indenter_radius;
  limits_.force_max = limits_.sigma_max * m_.indenter_radius;
  limits_.reference_depth = 0.0;
  crown_ref_ = initializationCrown(m_, initialReference());
  crown_.position = crown_ref_;  // the session starts at its Initialization
  pot_ = potentiometer(m_, crown_.position, rng_);
}

double FydDevice::initialReference() const {
  // SS3 (table 4.1) when the model has it, else the middle of the range.
  for (const auto& s : m_.specimens)
    if (s.name == "SS3") return s.stiffness;
  return 0.5 * (limits_.sigma_min + limits_.sigma_max);
}

const char* FydDevice::refuseMode(ControlMode mode) const {
  if (mode == ControlMode::fa)
    return "F(A) tracking is the FYD-2's: the FYD's F(A) slope is k(P)/(2 pi R), set by the stiffness (configure a stiffness)";
  if (mode == ControlMode::manual) return "the FYD has no stretch motors: its crown follows the stiffness reference";
  return nullptr;
}

void FydDevice::configure(ControlMode mode, double reference) {
  if (mode == ControlMode::stiffness && reference > 0.0) crown_ref_ = m_.stiffness.inverse(reference);  // = initializationCrown
}

void FydDevice::tick(bool running, double finger_depth, DeviceReading& out) {
  const double dt = 1.0 / m_.rate;
  // The comparator on the potentiometer, behind the guard; idle or fault: the motor is off.
  const int s = running ? comparator_.step(crown_ref_, pot_) : 0;
  const int drive = guard_.filter(s, pot_, true, dt);
  crownStep(m_, crown_, drive, dt);
  pot_ = potentiometer(m_, crown_.position, rng_);
  ++ticks_;
  const double t = double(ticks_) * dt;
  const double k = m_.stiffness.at(std::clamp(crown_.position, m_.stiffness.x.front(), m_.stiffness.x.back()));
  const double depth = std::clamp(finger_depth, 0.0, m_.indenter_radius);
  const double force = k * depth + kForceNoise * unit_(rng_);  // F = k(P) delta (4.1.3)
  // The camera: the cap's area at exposure, delivered kLatency later.
  if (t + 1e-12 >= next_frame_t_) {
    next_frame_t_ += 1.0 / kFrameRate;
    const double a_true = 2.0 * std::numbers::pi * m_.indenter_radius * depth;
    const double a = depth > 0.0 ? std::max(0.0, a_true * (1.0 + kAreaNoise * unit_(rng_))) : 0.0;
    if (pending_count_ < int(pending_.size())) {
      pending_[(pending_head_ + pending_count_) % pending_.size()] = {t, t + kLatency, a};
      ++pending_count_;
    }
  }
  out.frame = false;
  if (pending_count_ > 0 && pending_[pending_head_].deliver_t <= t + 1e-12) {
    const Pending& p = pending_[pending_head_];
    out.frame = true;
    area_ = p.area;
    out.frame_capture_t = p.capture_t;
    pending_head_ = (pending_head_ + 1) % int(pending_.size());
    --pending_count_;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double k_meas = m_.stiffness.at(std::clamp(pot_, m_.stiffness.x.front(), m_.stiffness.x.back()));
  out.t = t;
  out.force = force;
  out.area = area_;
  out.depth_true = depth;
  out.depth_est = std::max(0.0, force) / k_meas;  // delta = F / k(P) at the measured crown
  out.stretch_cmd = out.stretch_measured = out.theta1 = out.theta2 = nan;  // the FYD-2's motors
  out.stiffness_true = depth > 0.0 ? k : 0.0;
  out.crown = pot_;
  out.crown_ref = crown_ref_;
}

const char* FydDevice::safetyName(int code) const { return softness::toString(CrownStatus(code)); }

}  // namespace bioaware::server
