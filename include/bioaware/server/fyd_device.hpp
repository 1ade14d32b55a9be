// The FYD of thesis ch. 4, simulated, as a dashboard Device: the stiffness reference becomes a
// crown reference (Initialization), the comparator of fig. 4.4 drives the crown motor, and a
// simulated finger presses the fabric over the indenter's spherical cap.
#pragma once

#include <array>
#include <random>

#include "bioaware/server/device.hpp"
#include "bioaware/softness/fyd.hpp"
#include "bioaware/softness/fyd_guard.hpp"

namespace bioaware::server {

/// The simulated FYD, one tick = 1 / crown control rate (1 kHz):
///  * P_ref = initializationCrown(sigma_r) (inverse of the characterization k(P), ch. 4.1.4);
///  * the comparator (CrownController with its deadband) on the potentiometer reading, behind
///    CrownGuard, drives crownStep (DC motor + screw, end stops);
///  * the finger at depth delta >= 0 meets F = k(P) delta (4.1.3) with the true crown P, the
///    load cell adds kForceNoise;
///  * the camera sees the indenter's spherical cap A = 2 pi R delta (delta <= R), so that
///    F = k / (2 pi R) A (fydForceFromArea), at kFrameRate with kLatency, kAreaNoise relative.
/// F(A) tracking and manual stretch are the FYD-2's: refused.
class FydDevice final : public Device {
 public:
  static constexpr double kForceNoise = 0.01;   ///< N, load cell (ASSUMED, as the FYD-2's)
  static constexpr double kFrameRate = 30.0;    ///< Hz, the web camera (ASSUMED, as the FYD-2's)
  static constexpr double kLatency = 0.1;       ///< s (ASSUMED, as the FYD-2's)
  static constexpr double kAreaNoise = 0.01;    ///< relative, 1 sigma (as Fyd2Simulator without rendering)

  FydDevice(const softness::FydModel& model, std::uint64_t seed);
  const DeviceInfo& info() const override { return info_; }
  const DeviceLimits& limits() const override { return limits_; }
  double dt() const override { return 1.0 / m_.rate; }
  double initialReference() const override;
  const char* refuseMode(ControlMode mode) const override;
  void configure(ControlMode mode, double reference) override;
  void restart() override {}
  void tick(bool running, double finger_depth, DeviceReading& out) override;
  int safety() const override { return int(guard_.status()); }
  void resetSafety() override { guard_.reset(); }
  const char* safetyName(int code) const override;
  /// The true crown position, m (tests).
  double crown() const { return crown_.position; }

 private:
  softness::FydModel m_;
  DeviceInfo info_;
  DeviceLimits limits_;
  softness::CrownController comparator_;
  softness::CrownGuard guard_;
  softness::CrownState crown_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  double crown_ref_ = 0.0, pot_ = 0.0;
  long ticks_ = 0;
  double next_frame_t_ = 0.0, area_ = 0.0;
  struct Pending { double capture_t, deliver_t, area; };
  std::array<Pending, 16> pending_{};
  int pending_head_ = 0, pending_count_ = 0;
};

}  // namespace bioaware::server
