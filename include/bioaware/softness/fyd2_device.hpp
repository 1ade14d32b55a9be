// Simulated FYD-2 (thesis ch. 5): two motors with the fabric as nonlinear springs (5.2), the
// PSoC position loop, 12-bit encoders, the load cell, the finger and the camera; and the
// safety supervisor that clamps commands and stops on load-cell overrange or a silent sensor.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>

#include "bioaware/core/fault_plan.hpp"
#include "bioaware/softness/contact_area.hpp"
#include "bioaware/softness/fyd2_model.hpp"
#include "bioaware/softness/synthetic_frame.hpp"

namespace bioaware::softness {

/// What the device's sensors report at one board tick.
struct Fyd2Reading {
  double t = 0.0;                ///< s
  double stretch_measured = 0.0; ///< theta_s = (theta_1 - theta_2)/2 from the encoders, rad
  double force = 0.0;            ///< load cell, N (saturated at its range)
  bool force_fresh = false;      ///< a new load-cell sample arrived this tick
  bool overrange = false;        ///< the load cell reads its full range
  bool frame_ready = false;      ///< a segmented camera frame arrived this tick
  double area = 0.0;             ///< its contact area, m^2 (0 = none found)
  double frame_capture_t = 0.0;  ///< when that frame was exposed, s (latency = t - this)
};

/// Ground truth of the simulated device (for metrics; a controller never sees it).
struct Fyd2Truth {
  double theta1 = 0.0, theta2 = 0.0, omega1 = 0.0, omega2 = 0.0;  ///< rad, rad/s
  double depth = 0.0;      ///< finger indentation delta, m
  double force = 0.0;      ///< N
  double area = 0.0;       ///< real contact area, m^2
  double lambda = 0.0;     ///< real fabric coefficient, N/m^2
  double stiffness() const { return 2.0 * lambda * depth; }  ///< (5.1), N/m
};

class Fyd2Simulator {
 public:
  /// `render_frames`: render and segment every camera frame (else the camera reports the
  /// true area plus 1% noise).
  Fyd2Simulator(const Fyd2Model& model, std::uint64_t seed, bool render_frames = true);
  /// Set-point of the board's position loop, as stretch angle (motor 1 at +theta_s,
  /// motor 2 at -theta_s, ch. 5.1).
  void commandStretch(double theta_s);
  /// The finger's indentation (kinematic: the subject moves it).
  void setFingerDepth(double depth_m) { finger_depth_ = depth_m; }
  /// Advances one board tick (1 / board_rate) and returns the readings.
  const Fyd2Reading& tick();
  const Fyd2Truth& truth() const { return truth_; }
  double dt() const { return 1.0 / model_.board_rate; }
  // Fault injection for the tests.
  void silenceLoadCell(bool silent) { load_cell_silent_ = silent; }
  void addExternalForce(double f) { external_force_ = f; }
  /// The sensor channels a fault plan may name: "force_N" (load cell), "stretch_rad"
  /// (encoders), "area_m2" (camera).
  static const std::vector<std::string>& faultChannels();
  /// Applies `plan` to every later reading (none by default): values as the plan says, a
  /// dropped or disconnected tick delivers no load-cell sample and no frame and repeats the
  /// last encoder reading, a clock jump shifts the reading's time stamp. Throws InputError
  /// for a channel the device does not have.
  void setFaultPlan(const FaultPlan& plan);

 private:
  void physics(double h);
  void camera();
  Fyd2Model model_;
  bool render_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  Fyd2Truth truth_;
  Fyd2Reading reading_;
  double command_ = 0.0, finger_depth_ = 0.0, external_force_ = 0.0;
  bool load_cell_silent_ = false;
  long ticks_ = 0;
  double next_frame_t_ = 0.0;
  struct Pending { double capture_t, deliver_t, area; };
  std::array<Pending, 64> pending_{};
  int pending_head_ = 0, pending_count_ = 0;
  SyntheticFrameSpec spec_;
  AutoSegmenter segmenter_;
  std::uint64_t frame_seed_ = 1;
  std::optional<FaultInjector> faults_;
  double delivered_stretch_ = 0.0, delivered_force_ = 0.0;
  void injectFaults();
};

enum class SafetyStatus {
  ok = 0,
  overrange,               ///< the load cell reads its full range: the fabric is relaxed
  load_cell_silent,        ///< no (finite) load-cell sample for silent_timeout: motors held
  load_cell_frozen,        ///< the same load-cell value repeated for silent_timeout: motors held
  load_cell_out_of_range,  ///< a load-cell value outside [0, range] (impossible): motors held
  encoder_fault,           ///< stretch reading not finite or outside the travel: motors held
};
const char* toString(SafetyStatus s);

/// Sits between a controller and the board: clamps the stretch command to the characterized
/// range and its rate, relaxes the fabric (stretch_min) when the load cell reaches its range,
/// holds the motors when the load cell has been silent (or non-finite) for `silent_timeout`,
/// has repeated one value strictly inside its range that long (a stuck cell: a live one is
/// noisy), or reads outside [-kForceMargin range, range], and when the encoders read NaN or more than
/// kEncoderMargin_rad outside [stretch_min, stretch_max]. Timeouts run on the supervisor's
/// own clock (the sum of `dt`), so a jump of the readings' time stamps cannot hide a silence.
/// A fault latches until `reset()`. Never throws, never allocates. `model` must outlive the supervisor.
class SafetySupervisor {
 public:
  static constexpr double kEncoderMargin_rad = 0.1;  ///< PD overshoot allowed past the travel
  static constexpr double kForceMargin = 0.05;        ///< a tared cell may read this much of its range below 0
  explicit SafetySupervisor(const Fyd2Model& model) : m_(model) {}
  /// The command to send this tick.
  double filter(double requested, const Fyd2Reading& r, double dt);
  SafetyStatus status() const { return status_; }
  void reset() { status_ = SafetyStatus::ok; started_ = false; }

 private:
  const Fyd2Model& m_;
  SafetyStatus status_ = SafetyStatus::ok;
  bool started_ = false;
  double last_force_t_ = 0.0, last_cmd_ = 0.0, hold_ = 0.0;
  double now_ = 0.0, last_change_t_ = 0.0, last_force_ = -1.0;
};

}  // namespace bioaware::softness
