// JSON view of a tracking session's result.
#include "bioaware/runtime/fyd2_track_json.hpp"

namespace bioaware::runtime {

Json toJson(const TrackResult& r) {
  Json out{{"mode", toString(r.mode)},  {"controller", toString(r.controller)}, {"simulated", r.simulated},
           {"duration_s", r.duration_s}, {"presses", r.presses}, {"safety", softness::toString(r.safety)},
           {"signal", r.signal}};
  const auto put = [&out](const char* key, const auto& v) {
    if (v) out[key] = *v;
  };
  put("clamped_from", r.clamped_from);
  put("simulated_s", r.simulated_s);
  put("regime", r.regime);
  put("reference_N_per_mm", r.reference_N_per_mm);
  put("rmse_N_per_mm", r.rmse_N_per_mm);
  put("samples", r.samples);
  put("specimen", r.specimen);
  put("xi_N_per_mm4", r.xi_N_per_mm4);
  put("within25_fraction", r.within25_fraction);
  put("area_rmse_mm2", r.area_rmse_mm2);
  put("area_rmsep", r.area_rmsep);
  put("pairs", r.pairs);
  return out;
}

}  // namespace bioaware::runtime
