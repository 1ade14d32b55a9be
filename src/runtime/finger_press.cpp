// The finger-press profile: press, hold, release, pause.
#include "bioaware/runtime/finger_press.hpp"

#include <algorithm>

namespace bioaware::runtime {

void FingerPress::press(double force_N, int count, double delay_s) {
  target_N_ = force_N;
  left_ = count;
  if (phase_ == Phase::Rest) phase_ = Phase::Pause, timer_s_ = spec_.pause_s - std::clamp(delay_s, 0.0, spec_.pause_s);
}

void FingerPress::withdraw() {
  left_ = 0;
  if (phase_ == Phase::Press || phase_ == Phase::Hold) phase_ = Phase::Release;
}

double FingerPress::step(double force_N, double dt_s) {
  switch (phase_) {
    case Phase::Rest:
      break;
    case Phase::Press:
      depth_m_ += spec_.speed_m_per_s * dt_s;
      if (force_N >= target_N_ || depth_m_ >= spec_.max_depth_m) phase_ = Phase::Hold, timer_s_ = 0.0;
      break;
    case Phase::Hold:
      if ((timer_s_ += dt_s) >= spec_.hold_s) phase_ = Phase::Release;
      break;
    case Phase::Release:
      depth_m_ -= spec_.speed_m_per_s * dt_s;
      if (depth_m_ <= kRestDepth_m) {
        ++completed_;
        phase_ = left_ != 0 ? Phase::Pause : Phase::Rest;
        timer_s_ = 0.0;
      }
      break;
    case Phase::Pause:
      if ((timer_s_ += dt_s) >= spec_.pause_s) {
        if (left_ != 0) {
          if (left_ > 0) --left_;
          phase_ = Phase::Press, ++started_;
        } else {
          phase_ = Phase::Rest;
        }
      }
      break;
  }
  return depth_m_;
}

}  // namespace bioaware::runtime
