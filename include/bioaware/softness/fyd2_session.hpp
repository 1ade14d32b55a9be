// A tracking session on the simulated FYD-2: the finger presses at its speed up to the
// subject's force and releases, a controller runs behind the safety supervisor, and the
// thesis's figures are computed (stiffness RMSE; F(A) within +-25%, area RMSE and RMSEP).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bioaware/softness/fyd2_control.hpp"

namespace bioaware::softness {

enum class TrackingMode { stiffness, fa };

struct SessionOptions {
  TrackingMode mode = TrackingMode::stiffness;
  bool improved = false;     ///< the improved controller instead of the thesis's
  double reference = 0.0;    ///< sigma_r [N/m] or xi_r [N/m^4]; 0 = the model's default / specimen 1
  double duration_s = 10.0;
  std::uint64_t seed = 1;
  bool render_frames = true; ///< F(A) mode: render and segment every frame (stiffness mode never does)
  int log_every = 10;        ///< board ticks between logged samples
  std::function<void(double)> progress;  ///< optional: called with the fraction done, ~every 1 %
};

struct SessionLog {
  std::vector<double> t, depth_mm, force_N, stretch_deg, stiffness_true_N_per_mm, stiffness_reference_N_per_mm;
  // F(A) pairs at every camera frame in the force window: measured area and force at exposure.
  std::vector<double> pair_area_mm2, pair_force_N, pair_reference_area_mm2, pair_t;
};

struct SessionResult {
  SessionLog log;
  double stiffness_rmse_N_per_mm = 0.0;  ///< true sigma vs sigma_r over the evaluated samples
  int stiffness_samples = 0;
  double within25_fraction = 0.0;        ///< F within +-25% of xi_r A_m^2
  double area_rmse_mm2 = 0.0;            ///< A_m vs A_r = sqrt(F / xi_r)
  double area_rmsep = 0.0;               ///< area RMSE / max A_r (fraction)
  int fa_pairs = 0;
  SafetyStatus safety = SafetyStatus::ok;
  int presses = 0;
  bool stopped = false;  ///< ended early by a stop request (core/stop.hpp): the figures cover the time run
};

/// Runs a session. Throws InputError for a non-positive duration or reference. A stop
/// request (SIGINT/SIGTERM) ends it at the next tick.
SessionResult runSession(const Fyd2Model& model, const SessionOptions& options);

}  // namespace bioaware::softness
