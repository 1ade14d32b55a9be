// The FYD-2's safety supervisor: clamp, rate limit, relax on overrange, hold on a bad sensor.
#include "bioaware/softness/fyd2_safety.hpp"

#include <algorithm>
#include <cmath>

namespace bioaware::softness {

const char* toString(SafetyStatus s) {
  switch (s) {
    case SafetyStatus::Ok: return "ok";
    case SafetyStatus::Overrange: return "load_cell_overrange";
    case SafetyStatus::LoadCellSilent: return "load_cell_silent";
    case SafetyStatus::LoadCellFrozen: return "load_cell_frozen";
    case SafetyStatus::LoadCellOutOfRange: return "load_cell_out_of_range";
    case SafetyStatus::EncoderFault: return "encoder_fault";
  }
  return "unknown";
}

double SafetySupervisor::filter(double requested_rad, const Fyd2Reading& r, double dt_s) {
  // Own clock: the sum of dt_s (a reading's time stamp may jump; see the header).
  if (!started_) {
    started_ = true;
    now_s_ = 0.0;
    last_force_t_s_ = last_change_t_s_ = 0.0;
    last_force_N_ = -1.0;
    last_cmd_rad_ = std::isfinite(r.stretch_measured_rad) ? std::clamp(r.stretch_measured_rad, m_.stretch_min_rad, m_.stretch_max_rad)
                                                  : m_.stretch_min_rad;
  } else if (std::isfinite(dt_s) && dt_s > 0.0) {
    now_s_ += dt_s;
  }
  const bool encoder_ok = std::isfinite(r.stretch_measured_rad) &&
                          r.stretch_measured_rad >= m_.stretch_min_rad - kEncoderMargin_rad &&
                          r.stretch_measured_rad <= m_.stretch_max_rad + kEncoderMargin_rad;
  // A non-finite reading is no reading: it counts as silence.
  const bool sane = std::isfinite(r.force_N) && std::isfinite(r.stretch_measured_rad);
  const bool fresh = r.force_fresh && sane;
  if (fresh) {
    last_force_t_s_ = now_s_;
    if (r.force_N != last_force_N_) last_change_t_s_ = now_s_, last_force_N_ = r.force_N;
  }
  const bool inside = r.force_N > 0.0 && r.force_N < m_.load_cell_range_N;
  if (status_ == SafetyStatus::Ok) {
    SafetyStatus hold_for = SafetyStatus::Ok;
    if (fresh && r.overrange) {
      status_ = SafetyStatus::Overrange;
    } else if (!encoder_ok) {
      hold_for = SafetyStatus::EncoderFault;
    } else if (fresh && (r.force_N < -kForceMargin * m_.load_cell_range_N || r.force_N > m_.load_cell_range_N)) {
      hold_for = SafetyStatus::LoadCellOutOfRange;
    } else if (now_s_ - last_force_t_s_ > m_.silent_timeout_s) {
      hold_for = SafetyStatus::LoadCellSilent;
    } else if (fresh && inside && m_.load_cell_noise_N > 0.0 && now_s_ - last_change_t_s_ > m_.silent_timeout_s) {
      hold_for = SafetyStatus::LoadCellFrozen;
    }
    if (hold_for != SafetyStatus::Ok) {
      status_ = hold_for;
      hold_rad_ = encoder_ok ? std::clamp(r.stretch_measured_rad, m_.stretch_min_rad, m_.stretch_max_rad) : last_cmd_rad_;
    }
  }
  double target = requested_rad;
  if (!std::isfinite(target)) target = last_cmd_rad_;
  if (status_ == SafetyStatus::Overrange) target = m_.stretch_min_rad;  // relax the fabric
  if (status_ != SafetyStatus::Ok && status_ != SafetyStatus::Overrange) target = hold_rad_;  // hold still
  target = std::clamp(target, m_.stretch_min_rad, m_.stretch_max_rad);
  if (status_ == SafetyStatus::Ok) {
    const double step = m_.max_stretch_rate_rad_per_s * dt_s;
    target = std::clamp(target, last_cmd_rad_ - step, last_cmd_rad_ + step);
  }
  last_cmd_rad_ = target;
  return target;
}

}  // namespace bioaware::softness
