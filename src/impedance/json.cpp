// JSON views of impedance results: observation, simulation, regimes, search cells.
#include "bioaware/impedance/json.hpp"

#include <sstream>

namespace bioaware::impedance {

Json toJson(const ImpedanceErrors& e) {
  return {{"stiffness_mre", numberOrNull(e.stiffness_mre)},
          {"damping_mre", numberOrNull(e.damping_mre)},
          {"inertia_mre", numberOrNull(e.inertia_mre)}};
}

Json toJson(const ObserveErrors& e) {
  Json j = toJson(static_cast<const ImpedanceErrors&>(e));
  j["start_s"] = e.start_s;
  j["scored_estimates"] = e.scored_estimates;
  return j;
}

Json toJson(const ObserveResult& r) {
  Json j = {{"samples", r.samples},
            {"skipped_samples", r.skipped_samples},
            {"sample_time_s", r.sample_time_s},
            {"final",
             {{"stiffness_Nm_per_rad", numberOrNull(r.final.stiffness_Nm_per_rad)},
              {"damping_Nms_per_rad", numberOrNull(r.final.damping_Nms_per_rad)},
              {"inertia_kgm2", numberOrNull(r.final.inertia_kgm2)}}},
            {"warnings", r.warnings}};
  if (r.errors) j["errors"] = toJson(*r.errors);
  return j;
}

Json toJson(const ImpedanceRegime& r) {
  Json j = {{"sample_time_s", r.sample_time_s},
            {"duration_s", r.duration_s},
            {"motion_scale", r.motion_scale},
            {"stiffness_mean_scale", r.stiffness_mean_scale},
            {"stiffness_variation_scale", r.stiffness_variation_scale},
            {"frequency_scale", r.frequency_scale},
            {"encoder_bits", r.encoder_bits},
            {"torque_noise_fraction", r.torque_noise_fraction},
            {"discrete_model", toString(r.discrete_model)},
            {"angle_unit", toString(r.angle_unit)}};
  if (!r.tau_ext.sines.empty()) {  // one line, e.g. "0.5 N m at 0.7 Hz"
    std::string text;
    for (const auto& s : r.tau_ext.sines) {
      std::ostringstream o;
      o << (text.empty() ? "" : " + ") << s.amplitude_Nm << " N m at " << s.frequency_Hz << " Hz";
      text += o.str();
    }
    j["tau_ext"] = text;
  }
  return j;
}

Json toJson(const RegimeCell& c) {
  Json j = toJson(c.regime);
  j["baseline"] = toJson(c.baseline);
  j["improved"] = toJson(c.improved);
  j["baseline_combined"] = toJson(c.baseline_combined);
  j["reproduced"] = c.score.reproduced;
  j["improved_half"] = c.score.improved_half;
  j["distance"] = numberOrNull(c.score.distance);
  if (!c.failure.empty()) j["failure"] = c.failure;
  return j;
}

Json toJson(const SimulateResult& r) {
  Json j = {{"samples", r.samples},
            {"model", r.model},
            {"stiffness_range_Nm_per_rad", {r.stiffness_range_Nm_per_rad[0], r.stiffness_range_Nm_per_rad[1]}},
            {"damping_Nms_per_rad", r.damping_Nms_per_rad},
            {"inertia_kgm2", r.inertia_kgm2},
            {"motor_inertia_kgm2", r.motor_inertia_kgm2},
            {"motor_damping_Nms_per_rad", r.motor_damping_Nms_per_rad}};
  if (r.faults) j["faults"] = {{"plan", r.faults->plan}, {"delivered", r.faults->delivered}, {"dropped", r.faults->dropped}};
  j["signal"] = r.signal;
  return j;
}

Json toJson(const RegimeSearchSummary& s) {
  return {{"model", s.model},
          {"figure", s.figure},
          {"thesis", {{"stiffness_mre", s.thesis.stiffness_mre},
                      {"damping_mre", s.thesis.damping_mre},
                      {"inertia_mre", s.thesis.inertia_mre}}},
          {"factor", s.factor},
          {"cells", s.cells},
          {"reproduced", s.reproduced},
          {"reproduced_and_improved_half", s.reproduced_and_improved_half},
          {"best", s.best ? toJson(*s.best) : Json(nullptr)},
          {"closest", s.closest ? toJson(*s.closest) : Json(nullptr)}};
}

}  // namespace bioaware::impedance
