// `softness track`: the reference chosen and checked against the FYD-2's limits, the session run.
#include "bioaware/runtime/fyd2_track.hpp"

#include <cmath>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/core/limits.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/runtime/fyd2_device.hpp"

namespace bioaware::runtime {

ControlMode parseTrackMode(const std::string& text, const std::string& field) {
  if (text == "stiffness") return ControlMode::Stiffness;
  if (text == "fa") return ControlMode::Fa;
  throw InputError(field, "must be 'stiffness' or 'fa', got " + showValue(text));
}

Fyd2ControllerFamily parseControllerFamily(const std::string& text, const std::string& field) {
  if (text == "thesis") return Fyd2ControllerFamily::Thesis;
  if (text == "improved") return Fyd2ControllerFamily::Improved;
  throw InputError(field, "must be 'thesis' or 'improved', got " + showValue(text));
}

TrackResult track(const softness::Fyd2Model& base, const TrackRequest& r) {
  const bool stiffness = r.mode == ControlMode::Stiffness;
  if (r.mode == ControlMode::Manual) throw InputError("mode", "must be 'stiffness' or 'fa', got 'manual'");
  if (r.specimen != 1 && r.specimen != 2) throw InputError("specimen", "must be 1 or 2, got " + showValue(r.specimen));
  if (!(r.duration_s > 0.0) || !(r.duration_s <= kMaxTrackDuration_s)) {
    throw InputError("duration_s", "must be in (0, " + showValue(kMaxTrackDuration_s) + "] s, got " + showValue(r.duration_s));
  }
  if (!(r.reference_SI >= 0.0)) throw InputError("reference_SI", "must be > 0 (0: the default), got " + showValue(r.reference_SI));
  softness::Fyd2Model m = base;
  if (!r.regime.empty()) m = softness::inRegime(m, softness::findRegime(m, r.regime), stiffness);
  // The FYD-2 renders what its characterization reaches (the dashboard's limits): a reference
  // beyond is refused with the range, not run into an RMSE of the distance. Checked in the
  // units a user gives them (N/mm, N/mm^4).
  const DeviceLimits lim = deviceLimits(m);
  const double to_display = stiffness ? 1e-3 : 1e-12;
  const double fallback = stiffness ? m.sigma_ref_N_per_m : (r.specimen == 1 ? m.xi_specimen1_N_per_m4 : m.xi_specimen2_N_per_m4);
  const double asked = (r.reference_SI > 0.0 ? r.reference_SI : fallback) * to_display;
  const Limits range = stiffness ? Limits{lim.sigma_min_N_per_m * 1e-3, lim.sigma_max_N_per_m * 1e-3}
                                 : Limits{lim.xi_min_N_per_m4 * 1e-12, lim.xi_max_N_per_m4 * 1e-12};
  bool clamped = false;
  const double reference = withinLimits(asked, range, r.clamp, clamped, "reference_SI",
                                        stiffness ? "stiffness" : "F(A) coefficient", stiffness ? "N/mm" : "N/mm^4", "the FYD-2");
  SessionOptions so;
  so.mode = r.mode;
  so.controller = r.controller;
  so.reference_SI = reference / to_display;
  so.duration_s = r.duration_s;
  so.seed = r.seed;
  so.render_frames = r.render_frames;
  so.progress = r.progress;
  TrackResult out;
  out.session = runSession(m, so);
  const SessionResult& s = out.session;
  out.mode = r.mode;
  out.controller = r.controller;
  out.duration_s = r.duration_s;
  out.presses = s.presses;
  out.safety = s.safety;
  out.signal = s.stopped ? stopSignal() : 0;
  if (clamped) out.clamped_from = asked;
  if (s.stopped) out.simulated_s = s.log.t_s.empty() ? 0.0 : s.log.t_s.back();
  if (!r.regime.empty()) out.regime = r.regime;
  if (stiffness) {
    out.reference_N_per_mm = reference;
    out.rmse_N_per_mm = s.stiffness_rmse_N_per_mm;
    out.samples = s.stiffness_samples;
  } else {
    out.specimen = r.specimen;
    out.xi_N_per_mm4 = reference;
    out.within25_fraction = s.within25_fraction;
    out.area_rmse_mm2 = s.area_rmse_mm2;
    out.area_rmsep = s.area_rmsep;
    out.pairs = s.fa_pairs;
  }
  return out;
}

void writeTrackLog(const std::string& path, const SessionLog& log) {
  CsvWriter w(path, {"t_s", "depth_mm", "force_N", "stretch_deg", "stiffness_N_per_mm"}, 1000);
  for (std::size_t i = 0; i < log.t_s.size(); ++i) {
    w.row({log.t_s[i], log.depth_mm[i], log.force_N[i], log.stretch_deg[i], log.stiffness_true_N_per_mm[i]});
  }
  w.flush();
}

}  // namespace bioaware::runtime
