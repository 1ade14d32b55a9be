// A tracking session on the simulated FYD-2 (`softness track`, the reproduction, Python's
// run_session): the finger presses at its speed up to the subject's force and releases, the
// device's tick runs the model's controller behind the safety supervisor, and the thesis's
// figures are computed (stiffness RMSE; F(A) within +-25%, area RMSE and RMSEP).
#pragma once

#include <cstdint>
#include <vector>

#include "bioaware/runtime/device.hpp"
#include "bioaware/runtime/fyd2_controllers.hpp"
#include "bioaware/softness/fyd2_model.hpp"
#include "bioaware/softness/fyd2_safety.hpp"

namespace bioaware::runtime {

struct SessionOptions {
  ControlMode mode = ControlMode::Stiffness;  ///< Stiffness or Fa
  Fyd2ControllerFamily controller = Fyd2ControllerFamily::Thesis;
  double reference_SI = 0.0;  ///< sigma_r [N/m] or xi_r [N/m^4]; 0 = the model's sigma_r / specimen 1
  double duration_s = 10.0;
  std::uint64_t seed = 1;
  bool render_frames = true;  ///< F(A) mode: render and segment every frame (stiffness mode never does)
  int log_every = 10;         ///< board ticks between logged samples
};

struct SessionLog {
  std::vector<double> t_s, depth_mm, force_N, stretch_deg, stiffness_true_N_per_mm, stiffness_reference_N_per_mm;
  // F(A) pairs at every camera frame in the force window: measured area and force at exposure.
  std::vector<double> pair_area_mm2, pair_force_N, pair_reference_area_mm2, pair_t_s;
};

struct SessionResult {
  SessionLog log;
  double stiffness_rmse_N_per_mm = 0.0;  ///< true sigma vs sigma_r over the evaluated samples
  int stiffness_samples = 0;
  double within25_fraction = 0.0;        ///< F within +-25% of xi_r A_m^2
  double area_rmse_mm2 = 0.0;            ///< A_m vs A_r = sqrt(F / xi_r)
  double area_rmsep = 0.0;               ///< area RMSE / max A_r (fraction)
  int fa_pairs = 0;
  softness::SafetyStatus safety = softness::SafetyStatus::Ok;
  int presses = 0;                       ///< presses begun
  bool stopped = false;                  ///< ended early by a stop request (bioaware::stopRequested())
};

/// Runs a session of `options.duration_s` (less if a stop is requested: the motors are halted
/// and `stopped` says so). Throws InputError for a non-positive duration, a negative reference,
/// a manual mode or log_every < 1.
SessionResult runSession(const softness::Fyd2Model& model, const SessionOptions& options);

}  // namespace bioaware::runtime
