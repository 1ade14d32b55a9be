// F(A) pairs (thesis figs. 5.8-5.10): each camera frame's contact area with the load-cell
// force at that frame's exposure, not at its (later) delivery, within the evaluated force range.
#pragma once

#include <array>

#include "bioaware/runtime/device.hpp"

namespace bioaware::runtime {

class FaPairing {
 public:
  /// `dt_s`: the device's tick; forces outside [force_lo_N, force_hi_N] make no pair.
  FaPairing(double dt_s, double force_lo_N, double force_hi_N) : dt_s_(dt_s), lo_N_(force_lo_N), hi_N_(force_hi_N) {}
  /// Records the tick's force, then: true when `r` delivers a frame with a contact area whose
  /// exposure force (looked up at its tick, up to kHistory ticks back) is within the range.
  /// Never allocates nor throws.
  bool update(const DeviceReading& r, double& area_m2, double& force_N);

  static constexpr std::size_t kHistory = 2048;  ///< ticks of force kept (2 s at 1 kHz)

 private:
  double dt_s_, lo_N_, hi_N_;
  std::array<double, kHistory> force_N_{};
};

}  // namespace bioaware::runtime
