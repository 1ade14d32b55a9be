// `softness track` as one typed call: a tracking session on the simulated FYD-2 (ch. 5.3.2-
// 5.3.3) in a mode, a model regime, at a reference checked against what the FYD-2 renders.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "bioaware/runtime/fyd2_session.hpp"

namespace bioaware::runtime {

/// "stiffness" | "fa" (a session has no manual mode); InputError(field, ...) otherwise.
ControlMode parseTrackMode(const std::string& text, const std::string& field);
/// "thesis" | "improved"; InputError(field, ...) otherwise.
Fyd2ControllerFamily parseControllerFamily(const std::string& text, const std::string& field);

/// The longest session a request may ask, s (a 10-minute experiment; at 1 kHz its log is ~1 MB).
inline constexpr double kMaxTrackDuration_s = 600.0;

struct TrackRequest {
  ControlMode mode = ControlMode::Stiffness;  ///< Stiffness (sigma_r) or Fa (F = xi A^2)
  Fyd2ControllerFamily controller = Fyd2ControllerFamily::Improved;
  int specimen = 1;         ///< Fa: silicone specimen 1 or 2 (fig. 5.8), whose xi is the default reference
  /// sigma_r [N/m] or xi_r [N/m^4]; 0: the model's sigma_r, or the specimen's xi. Within what
  /// the FYD-2 renders (deviceLimits) unless `clamp`.
  double reference_SI = 0.0;
  double duration_s = 10.0;  ///< (0, kMaxTrackDuration_s]
  std::uint64_t seed = 1;
  std::string regime;        ///< a regime of the model's `regimes` ("thesis", "hard"), "" for none
  bool render_frames = true; ///< Fa: render and segment every camera frame
  bool clamp = false;        ///< a reference beyond the FYD-2's range runs at the nearest limit
  std::function<void(double)> progress;  ///< optional: the fraction done, ~every 1 %
};

/// What `softness track --json` prints (the JSON keys are these fields' names; those of the
/// other mode absent, `session` aside). References in the CLI's units, N/mm and N/mm^4.
struct TrackResult {
  ControlMode mode = ControlMode::Stiffness;
  Fyd2ControllerFamily controller = Fyd2ControllerFamily::Improved;
  bool simulated = true;
  double duration_s = 0.0;
  int presses = 0;
  softness::SafetyStatus safety = softness::SafetyStatus::Ok;
  int signal = 0;                      ///< the stop signal that ended the session early, 0: none
  std::optional<double> clamped_from;  ///< the reference asked for (N/mm or N/mm^4), when clamped
  std::optional<double> simulated_s;   ///< the time simulated, when stopped early
  std::optional<std::string> regime;
  // stiffness mode
  std::optional<double> reference_N_per_mm, rmse_N_per_mm;
  std::optional<int> samples;
  // F(A) mode
  std::optional<int> specimen;
  std::optional<double> xi_N_per_mm4, within25_fraction, area_rmse_mm2, area_rmsep;
  std::optional<int> pairs;
  SessionResult session;  ///< the whole session: its log (`softness track --csv`)
};

/// Runs the session (runSession). Throws InputError naming the field: specimen (not 1 or 2),
/// duration_s, reference_SI (negative, not finite, beyond the FYD-2's range without clamp),
/// regime (none of the model's).
TrackResult track(const softness::Fyd2Model& model, const TrackRequest& request);

/// The session log as `softness track --csv` writes it: t_s, depth_mm, force_N, stretch_deg,
/// stiffness_N_per_mm (the true stiffness), one row per logged sample.
void writeTrackLog(const std::string& path, const SessionLog& log);

}  // namespace bioaware::runtime
