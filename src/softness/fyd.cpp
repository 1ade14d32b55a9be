// FYD: characterization, Initialization, crown drive and comparator, VR cone geometry.
#include "bioaware/softness/fyd.hpp"
#include "bioaware/softness/model_text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bioaware/core/error.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/core/yaml.hpp"

namespace bioaware::softness {

static FydModel readFydModel(const yaml::Field& root);
FydModel loadFydModel(const std::string& path) { return yaml::readWhole(yaml::loadFile(path), readFydModel); }
FydModel parseFydModel(const std::string& yaml_text, const std::string& source) {
  return yaml::readWhole(yaml::loadString(yaml_text, source), readFydModel);
}

static FydModel readFydModel(const yaml::Field& root) {
  FydModel m;
  const auto sp = root["specimens"];
  const auto names = sp["names"];
  const auto k = sp["stiffness_N_per_mm"].asVector(int(names.size()));
  const auto p = sp["crown_mm"].asVector(int(names.size()));
  const auto pr = sp["casr_pressure_bar"].asVector(int(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    m.specimens.push_back({names[i].asString(), k[int(i)] * 1e3, p[int(i)] * 1e-3, pr[int(i)]});
  }
  const auto ch = root["characterization"];
  const auto cp = ch["crown_mm"].asVector();
  const auto ck = ch["stiffness_N_per_mm"].asVector(int(cp.size()));
  if (cp.size() < 2) throw InputError(ch["crown_mm"].path, "needs at least 2 positions");
  for (int i = 0; i < cp.size(); ++i) {
    if (i > 0 && !(cp[i] > cp[i - 1])) throw InputError(ch["crown_mm"][i].path, "must increase, got " + showValue(cp[i]));
    if (i > 0 && !(ck[i] > ck[i - 1])) throw InputError(ch["stiffness_N_per_mm"][i].path, "must increase, got " + showValue(ck[i]));
    m.stiffness.x.push_back(cp[i] * 1e-3);
    m.stiffness.y.push_back(ck[i] * 1e3);
  }
  m.indenter_radius_m = ch["indenter_radius_mm"].asPositive() * 1e-3;
  const auto tp = ch["threshold_crown_mm"].asVector();
  const auto tl = ch["threshold_levels"].asVector(int(tp.size()));
  for (int i = 0; i < tp.size(); ++i) m.thresholds.crown_m.push_back(tp[i] * 1e-3), m.thresholds.threshold.push_back(tl[i]);
  thresholdAtCrown(m.thresholds, 0.0);  // validates the table
  const auto cam = root["camera"];
  const auto res = cam["resolution_px"].asVector(2);
  m.width_px = int(res[0]), m.height_px = int(res[1]);
  m.frame_area_m2 = cam["frame_area_mm2"].asPositive() * 1e-6;
  const auto d = root["crown_drive"];
  m.supply_V = d["supply_V"].asPositive();
  m.resistance_ohm = d["resistance_ohm"].asPositive();
  m.torque_constant_N_m_per_A = d["torque_constant_N_m_per_A"].asPositive();
  m.rotor_inertia_kg_m2 = d["rotor_inertia_kg_m2"].asPositive();
  m.viscous_N_m_s_per_rad = d["viscous_N_m_s_per_rad"].asNonNegative();
  m.screw_lead_m = d["screw_lead_mm"].asPositive() * 1e-3;
  m.gear_ratio = d["gear_ratio"].asPositive();
  const auto tr = d["travel_mm"].asInterval();
  m.travel_lo_m = tr[0] * 1e-3, m.travel_hi_m = tr[1] * 1e-3;
  m.pot_noise_m = d["potentiometer_noise_mm"].asNonNegative() * 1e-3;
  m.pot_quantum_m = d["potentiometer_quantum_mm"].asPositive() * 1e-3;
  m.rate_hz = d["control_rate_hz"].asPositive();
  m.deadband_m = d["deadband_mm"].asNonNegative() * 1e-3;
  m.restart_m = d["restart_mm"].asNonNegative() * 1e-3;
  if (m.restart_m < m.deadband_m) throw InputError(d["restart_mm"].path, "must be >= deadband_mm");
  m.vr_top_radius_m = d["vr_top_radius_mm"].asPositive() * 1e-3;
  const auto sim = root["simulation"];
  m.load_cell_noise_N = sim["load_cell_noise_N"].asNonNegative();
  m.frame_rate_hz = sim["frame_rate_hz"].asPositive();
  m.camera_latency_s = sim["camera_latency_s"].asNonNegative();
  m.area_noise = sim["area_noise"].asNonNegative();
  return m;
}

FydModel defaultFydModel() { return loadFydModel(findModel("softness/fyd.yaml").string()); }

double fydForceFromDepth(const FydModel& m, double crown, double depth) {
  return m.stiffness.at(std::clamp(crown, m.stiffness.x.front(), m.stiffness.x.back())) * std::max(0.0, depth);
}

double fydForceFromArea(const FydModel& m, double crown, double area) {
  const double k = m.stiffness.at(std::clamp(crown, m.stiffness.x.front(), m.stiffness.x.back()));
  return k / (2.0 * std::numbers::pi * m.indenter_radius_m) * std::max(0.0, area);
}

double initializationCrown(const FydModel& m, double stiffness) {
  if (!(stiffness > 0.0)) throw InputError("stiffness_N_per_mm", "must be > 0, got " + showValue(stiffness * 1e-3));
  return m.stiffness.inverse(stiffness);
}

Limits fydStiffnessRange(const FydModel& m) {
  const double a = m.stiffness.at(m.travel_lo_m), b = m.stiffness.at(m.travel_hi_m);
  return {std::min(a, b), std::max(a, b)};
}

void crownStep(const FydModel& m, CrownState& x, int s, double dt_s) {
  const int sub = 10;
  const double h = dt_s / sub;
  const double ke = m.torque_constant_N_m_per_A;  // SI: back-EMF constant = torque constant
  for (int k = 0; k < sub; ++k) {
    const double current = (s * m.supply_V - ke * x.omega_rad_per_s) / m.resistance_ohm;
    x.omega_rad_per_s += h * (m.torque_constant_N_m_per_A * current - m.viscous_N_m_s_per_rad * x.omega_rad_per_s) / m.rotor_inertia_kg_m2;
    x.position_m += h * x.omega_rad_per_s / m.gear_ratio * m.screw_lead_m / (2.0 * std::numbers::pi);  // motor -> screw -> crown
    if (x.position_m <= m.travel_lo_m || x.position_m >= m.travel_hi_m) {  // end stops
      x.position_m = std::clamp(x.position_m, m.travel_lo_m, m.travel_hi_m);
      x.omega_rad_per_s = 0.0;
    }
  }
}

int CrownController::step(double p_ref, double p_r) {
  // A NaN position would fall through both comparisons to -1 (drive down) with the deadband.
  if (!std::isfinite(p_ref) || !std::isfinite(p_r)) return 0;
  const double e = p_ref - p_r;
  if (!deadband_) return e > 0.0 ? 1 : (e < 0.0 ? -1 : 0);  // fig. 4.4 as written
  if (stopped_) {
    if (std::abs(e) <= m_.restart_m) return 0;
    stopped_ = false;
  } else if (std::abs(e) <= m_.deadband_m) {
    stopped_ = true;
    return 0;
  }
  return e > 0.0 ? 1 : -1;
}

double potentiometer(const FydModel& m, double position_m, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, m.pot_noise_m);
  return std::round((position_m + n(rng)) / m.pot_quantum_m) * m.pot_quantum_m;
}

IndentationCone indentationCone(double R, double area, double i) {
  if (!(R > 0.0)) throw InputError("top_radius", "must be > 0, got " + showValue(R));
  if (!(area >= 0.0)) throw InputError("contact_area", "must be >= 0, got " + showValue(area));
  if (!(i >= 0.0)) throw InputError("indentation", "must be >= 0, got " + showValue(i));
  IndentationCone c;
  c.R_m = R;
  c.r_m = std::sqrt(area / std::numbers::pi);  // assumption (a)
  if (!(c.r_m < R)) throw InputError("contact_area", "radius " + showValue(c.r_m) + " m is not smaller than the upper base " + showValue(R) + " m");
  c.i_m = i;
  c.h_m = R * i / (R - c.r_m);  // (4.6) = i + r* i / (R - r*), (4.4)-(4.5)
  return c;
}

Mesh indentationMesh(const IndentationCone& c, int segments, int rings) {
  if (segments < 3) throw InputError("segments", "must be >= 3, got " + showValue(segments));
  if (rings < 1) throw InputError("rings", "must be >= 1, got " + showValue(rings));
  Mesh mesh;
  // Ring j at depth z_j = i j / rings with radius R (1 - z_j / h) on the cone of height h.
  for (int j = 0; j <= rings; ++j) {
    const double z = c.i_m * j / rings;
    const double rad = c.h_m > 0.0 ? c.R_m * (1.0 - z / c.h_m) : c.R_m;
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * std::numbers::pi * k / segments;
      mesh.vertices.push_back({rad * std::cos(a), rad * std::sin(a), -z});
    }
  }
  for (int j = 0; j < rings; ++j) {
    for (int k = 0; k < segments; ++k) {
      const int a = j * segments + k, b = j * segments + (k + 1) % segments;
      const int a2 = a + segments, b2 = b + segments;
      mesh.triangles.push_back({a, b, b2});
      mesh.triangles.push_back({a, b2, a2});
    }
  }
  // The contact disc: a fan around its centre.
  const int centre = int(mesh.vertices.size());
  mesh.vertices.push_back({0.0, 0.0, -c.i_m});
  const int base = rings * segments;
  for (int k = 0; k < segments; ++k) mesh.triangles.push_back({centre, base + (k + 1) % segments, base + k});
  return mesh;
}

std::vector<IndentationCone> nestedCones(double R, const std::vector<double>& areas, const std::vector<double>& ind) {
  if (areas.size() != ind.size()) throw InputError("indentations", "needs one per area: " + showValue(areas.size()) + " areas, " + showValue(ind.size()) + " indentations");
  std::vector<IndentationCone> out;
  for (std::size_t k = 0; k < areas.size(); ++k) out.push_back(indentationCone(R, areas[k], ind[k]));
  return out;
}

}  // namespace bioaware::softness
