// JSON views of impedance regimes, errors and search cells.
#include "bioaware/reproduce/impedance_json.hpp"

#include <sstream>

namespace bioaware::reproduce {

Json errorsToJson(const impedance::ImpedanceErrors& e) {
  return {{"stiffness_mre", numberOrNull(e.stiffness_mre)},
          {"damping_mre", numberOrNull(e.damping_mre)},
          {"inertia_mre", numberOrNull(e.inertia_mre)}};
}

Json regimeToJson(const impedance::ImpedanceRegime& r) {
  Json j = {{"sample_time_s", r.sample_time_s},
            {"duration_s", r.duration_s},
            {"motion_scale", r.motion_scale},
            {"stiffness_mean_scale", r.stiffness_mean_scale},
            {"stiffness_variation_scale", r.stiffness_variation_scale},
            {"frequency_scale", r.frequency_scale},
            {"encoder_bits", r.encoder_bits},
            {"torque_noise_fraction", r.torque_noise_fraction},
            {"discrete_model", impedance::toString(r.discrete_model)},
            {"angle_unit", impedance::toString(r.angle_unit)}};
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

Json regimeCellToJson(const impedance::RegimeCell& c) {
  Json j = regimeToJson(c.regime);
  j["baseline"] = errorsToJson(c.baseline);
  j["improved"] = errorsToJson(c.improved);
  j["baseline_combined"] = errorsToJson(c.baseline_combined);
  j["reproduced"] = c.score.reproduced;
  j["improved_half"] = c.score.improved_half;
  j["distance"] = numberOrNull(c.score.distance);
  if (!c.failure.empty()) j["failure"] = c.failure;
  return j;
}

}  // namespace bioaware::reproduce
