// The plant the dashboard's DeviceLoop drives: one device with its own controller and safety
// (the simulated FYD-2, the FYD-2 motor board over serial, the simulated FYD), one tick at a time.
#pragma once

#include <string>

namespace bioaware::server {

enum class ControlMode : int { stiffness = 0, fa = 1, manual = 2 };

/// What the page and the hello message say about the device.
struct DeviceInfo {
  std::string name;        ///< "FYD-2", "FYD"
  std::string kind;        ///< "fyd2", "fyd"
  bool simulated = true;
  std::string controller;  ///< the controller it runs
  std::string link;        ///< how it is reached ("" for a simulation; "/dev/ttyUSB0 @ 115200 Bd")
  bool finger = true;      ///< a simulated finger presses it (else the subject does: press refused)
  bool camera = true;      ///< a camera measures the contact area (F(A) tracking needs it)
  double cone_top_radius = 0.0;  ///< R of the VR cone (4.2), m
};

/// The device's command limits, from its model (what the loop refuses beyond).
struct DeviceLimits {
  double sigma_min = 0.0, sigma_max = 0.0;  ///< N/m: attainable at the reference depth
  double xi_min = 0.0, xi_max = 0.0;        ///< N/m^4: lambda* within the characterization
  double stretch_min = 0.0, stretch_max = 0.0;  ///< rad
  double force_max = 0.0;                   ///< press force, N (the finger's maximum)
  double reference_depth = 0.0;             ///< m, the depth the limits are evaluated at
  double finger_max_depth = 0.0;            ///< m, the simulated finger stops there
};

/// One tick's measurements (SI; NaN for a quantity the device does not have or know).
struct DeviceReading {
  double t = 0.0;               ///< device time, s
  double force = 0.0;           ///< load cell, N
  double area = 0.0;            ///< latest camera contact area, m^2
  bool frame = false;           ///< a camera frame arrived this tick
  double frame_capture_t = 0.0; ///< its exposure time, s
  double depth_true = 0.0, depth_est = 0.0;          ///< m
  double stretch_cmd = 0.0, stretch_measured = 0.0;  ///< FYD-2 theta_s, rad
  double theta1 = 0.0, theta2 = 0.0;                 ///< FYD-2 motor angles, rad
  double stiffness_true = 0.0;                       ///< N/m
  double crown = 0.0, crown_ref = 0.0;               ///< FYD crown position (potentiometer) and reference, m
};

/// Every call but the constructor runs on the loop's thread: none may allocate, throw or
/// block beyond the device's own bounded timeouts.
class Device {
 public:
  virtual ~Device() = default;
  virtual const DeviceInfo& info() const = 0;
  virtual const DeviceLimits& limits() const = 0;
  /// One tick, s (the loop's period).
  virtual double dt() const = 0;
  /// The stiffness reference a session starts with, N/m.
  virtual double initialReference() const = 0;
  /// Why this device cannot take `mode` at all (nullptr: it can; the value's range is the
  /// loop's check against limits()).
  virtual const char* refuseMode(ControlMode mode) const = 0;
  /// The controller for a new reference (sigma_r [N/m], xi_r [N/m^4], theta_s [rad]).
  virtual void configure(ControlMode mode, double reference) = 0;
  /// The controller from a fresh state (Start).
  virtual void restart() = 0;
  /// One tick: run the controller when `running` (else relax / hold), the simulated finger
  /// at `finger_depth` m (ignored by real devices), measure into `out`.
  virtual void tick(bool running, double finger_depth, DeviceReading& out) = 0;
  /// 0 when healthy; else a latched fault code (see safetyName).
  virtual int safety() const = 0;
  virtual void resetSafety() = 0;
  /// The name of a safety code ("ok", "overrange", "board: timeout", ...): a string literal.
  virtual const char* safetyName(int code) const = 0;
};

}  // namespace bioaware::server
