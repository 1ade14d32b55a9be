// The crown drive's watchdog.
#include "bioaware/softness/fyd_guard.hpp"

#include <cmath>

namespace bioaware::softness {

const char* toString(CrownStatus s) {
  switch (s) {
    case CrownStatus::ok: return "ok";
    case CrownStatus::pot_silent: return "potentiometer_silent";
    case CrownStatus::pot_non_finite: return "potentiometer_non_finite";
    case CrownStatus::pot_out_of_range: return "potentiometer_out_of_range";
    case CrownStatus::pot_frozen: return "potentiometer_frozen";
  }
  return "unknown";
}

int CrownGuard::filter(int s, double p, bool fresh, double dt) noexcept {
  if (std::isfinite(dt) && dt > 0.0) now_ += dt;
  if (status_ != CrownStatus::ok) return 0;
  if (fresh) {
    if (!std::isfinite(p)) {
      status_ = CrownStatus::pot_non_finite;
      return 0;
    }
    if (p < m_.travel_lo - kTravelMargin_m || p > m_.travel_hi + kTravelMargin_m) {
      status_ = CrownStatus::pot_out_of_range;
      return 0;
    }
    last_fresh_t_ = now_;
    if (!have_p_ || p != last_p_) last_change_t_ = now_, last_p_ = p, have_p_ = true;
  }
  if (now_ - last_fresh_t_ > kSilentTimeout_s) {
    status_ = CrownStatus::pot_silent;
    return 0;
  }
  // Only a driven motor must move the wiper; at rest an unchanged reading is normal. The
  // crown rests at its travel ends, where the screw's stop holds it.
  const bool at_end = (s < 0 && last_p_ <= m_.travel_lo + kTravelMargin_m) || (s > 0 && last_p_ >= m_.travel_hi - kTravelMargin_m);
  if (s == 0 || at_end) {
    last_change_t_ = now_;
  } else if (now_ - last_change_t_ > kFrozenTimeout_s) {
    status_ = CrownStatus::pot_frozen;
    return 0;
  }
  return s;
}

}  // namespace bioaware::softness
