// F(A) pairs: a ring of forces by tick, looked up at each frame's exposure.
#include "bioaware/runtime/fa_pairing.hpp"

#include <cmath>

namespace bioaware::runtime {

bool FaPairing::update(const DeviceReading& r, double& area_m2, double& force_N) {
  if (!std::isfinite(r.t_s) || r.t_s < 0.0) return false;  // a clock jumped before zero: no slot
  const long now = std::lround(r.t_s / dt_s_);
  force_N_[std::size_t(now) % kHistory] = r.force_N;
  if (!r.frame || !(r.area_m2 > 0.0) || !std::isfinite(r.frame_capture_t_s)) return false;
  const long exposed = std::lround(r.frame_capture_t_s / dt_s_);
  if (exposed > now || now - exposed >= long(kHistory) || exposed < 0) return false;
  const double f = force_N_[std::size_t(exposed) % kHistory];
  if (!(f >= lo_N_ && f <= hi_N_)) return false;
  area_m2 = r.area_m2;
  force_N = f;
  return true;
}

}  // namespace bioaware::runtime
