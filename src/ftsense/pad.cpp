// The force-indentation laws of soft pads (Ciotti et al.'s soft-finger contact sensing: Hooke and
// quadratic; the power law of elastomer indentation) and their inverses.
#include "bioaware/ftsense/pad.hpp"

#include <algorithm>
#include <cmath>

#include "bioaware/core/error.hpp"

namespace bioaware::ftsense {

const char* toString(PadModel model) {
  switch (model) {
    case PadModel::None: return "none";
    case PadModel::Hooke: return "hooke";
    case PadModel::Quadratic: return "quadratic";
    case PadModel::Power: return "power";
  }
  return "none";
}

PadModel parsePadModel(const std::string& name, const std::string& field) {
  for (PadModel m : {PadModel::None, PadModel::Hooke, PadModel::Quadratic, PadModel::Power}) {
    if (name == toString(m)) return m;
  }
  throw InputError(field, "unknown pad model " + showValue(name) + " (none, hooke, quadratic, power)");
}

double padIndentation(const Pad& pad, double normal_force_N) {
  const double f = normal_force_N;
  if (!pad.soft() || !(f > 0.0)) return 0.0;
  double d = 0.0;
  switch (pad.model) {
    case PadModel::Hooke: d = f / pad.stiffness_N_per_m; break;  // f = k d
    case PadModel::Quadratic: {
      // k2 d^2 + k d - f = 0, the positive root written without cancellation.
      const double k = pad.stiffness_N_per_m;
      d = 2.0 * f / (k + std::sqrt(k * k + 4.0 * pad.stiffness_N_per_m2 * f));
      break;
    }
    case PadModel::Power: d = pad.thickness_m * std::pow(f / pad.force_at_thickness_N, 1.0 / pad.exponent); break;
    case PadModel::None: break;
  }
  return std::clamp(d, 0.0, pad.thickness_m);  // a squeezed-through pad sits on its core
}

void checkPad(const Pad& pad, const std::string& path) {
  if (!pad.soft()) return;
  auto positive = [&](double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InputError(path + "." + key, "must be > 0 and finite, got " + showValue(v));
  };
  positive(pad.thickness_m, "thickness_m");
  switch (pad.model) {
    case PadModel::Hooke: positive(pad.stiffness_N_per_m, "stiffness_N_per_m"); break;
    case PadModel::Quadratic:
      positive(pad.stiffness_N_per_m, "stiffness_N_per_m");
      if (!(pad.stiffness_N_per_m2 >= 0.0) || !std::isfinite(pad.stiffness_N_per_m2))
        throw InputError(path + ".stiffness_N_per_m2", "must be >= 0 and finite, got " + showValue(pad.stiffness_N_per_m2));
      break;
    case PadModel::Power:
      positive(pad.force_at_thickness_N, "force_at_thickness_N");
      positive(pad.exponent, "exponent");
      break;
    case PadModel::None: break;
  }
}

}  // namespace bioaware::ftsense
