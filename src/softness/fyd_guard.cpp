// The crown drive's watchdog.
#include "bioaware/softness/fyd_guard.hpp"

#include <cmath>

namespace bioaware::softness {

const char* toString(CrownStatus s) {
  switch (s) {
    case CrownStatus::Ok: return "ok";
    case CrownStatus::PotSilent: return "potentiometer_silent";
    case CrownStatus::PotNonFinite: return "potentiometer_non_finite";
    case CrownStatus::PotOutOfRange: return "potentiometer_out_of_range";
    case CrownStatus::PotFrozen: return "potentiometer_frozen";
  }
  return "unknown";
}

int CrownGuard::filter(int s, double p, bool fresh, double dt_s) noexcept {
  if (std::isfinite(dt_s) && dt_s > 0.0) now_s_ += dt_s;
  if (status_ != CrownStatus::Ok) return 0;
  if (fresh) {
    if (!std::isfinite(p)) {
      status_ = CrownStatus::PotNonFinite;
      return 0;
    }
    if (p < m_.travel_lo_m - kTravelMargin_m || p > m_.travel_hi_m + kTravelMargin_m) {
      status_ = CrownStatus::PotOutOfRange;
      return 0;
    }
    last_fresh_t_s_ = now_s_;
    if (!have_p_ || p != last_p_m_) last_change_t_s_ = now_s_, last_p_m_ = p, have_p_ = true;
  }
  if (now_s_ - last_fresh_t_s_ > kSilentTimeout_s) {
    status_ = CrownStatus::PotSilent;
    return 0;
  }
  // Only a driven motor must move the wiper; at rest an unchanged reading is normal. The
  // crown rests at its travel ends, where the screw's stop holds it.
  const bool at_end = (s < 0 && last_p_m_ <= m_.travel_lo_m + kTravelMargin_m) || (s > 0 && last_p_m_ >= m_.travel_hi_m - kTravelMargin_m);
  if (s == 0 || at_end) {
    last_change_t_s_ = now_s_;
  } else if (now_s_ - last_change_t_s_ > kFrozenTimeout_s) {
    status_ = CrownStatus::PotFrozen;
    return 0;
  }
  return s;
}

}  // namespace bioaware::softness
