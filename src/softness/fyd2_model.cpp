// FYD-2 characterization tables, contact-area model (5.3)-(5.11) and model loading.
#include "bioaware/softness/fyd2_model.hpp"
#include "bioaware/softness/model_text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bioaware/core/error.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/core/yaml.hpp"

namespace bioaware::softness {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::size_t segment(const std::vector<double>& v, double x) {
  const auto it = std::upper_bound(v.begin(), v.end(), x);
  std::size_t i = std::size_t(it - v.begin());
  return std::clamp<std::size_t>(i, 1, v.size() - 1);
}

}  // namespace

double MonotoneTable::at(double xq) const {
  const std::size_t i = segment(x, xq);
  const double t = (xq - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + t * (y[i] - y[i - 1]);
}

double MonotoneTable::inverse(double yq) const {
  if (yq <= y.front()) return x.front();
  if (yq >= y.back()) return x.back();
  const std::size_t i = segment(y, yq);
  const double t = (yq - y[i - 1]) / (y[i] - y[i - 1]);
  return x[i - 1] + t * (x[i] - x[i - 1]);
}

double MonotoneTable::slope(double xq) const {
  const std::size_t i = segment(x, xq);
  return (y[i] - y[i - 1]) / (x[i] - x[i - 1]);
}

double indentationFromForce(double force_N, double lambda) {
  return force_N > 0.0 && lambda > 0.0 ? std::sqrt(force_N / lambda) : 0.0;  // (5.3)
}

double stiffnessAt(double lambda, double delta) { return 2.0 * lambda * delta; }  // (5.1)

double fabricAngle(double delta, double l) { return std::atan(delta / l); }  // (5.4)

double contactAngle(double delta, double Rf, double l) {
  if (delta <= 0.0) return 0.0;
  const double db = delta - Rf;                  // (5.6) depth of the sphere centre
  const double HO = std::sqrt(l * l + db * db);  // (5.7)
  // Angle of OH from the downward vertical is pi - atan2(l, db); the lower tangent point A
  // lies acos(R_f / HO) further round (right angle at A).
  return std::numbers::pi - std::atan2(l, db) - std::acos(std::min(1.0, Rf / HO));
}

double contactAngleTangentFormula(double delta, double Rf, double l) {
  if (delta <= 0.0) return 0.0;
  const double db = delta - Rf;
  const double HA = std::sqrt(l * l + db * db - Rf * Rf);  // (5.8)
  // sin(phi) HA = db + R_f cos(phi)  ((5.9)-(5.10)); with t = tan(phi/2):
  // (db - R_f) t^2 - 2 HA t + (db + R_f) = 0, discriminant 4 l^2, root t = (l - HA)/(2 R_f - delta).
  return 2.0 * std::atan((l - HA) / (2.0 * Rf - delta));
}

double contactAngleAsPrinted(double delta, double Rf, double l) {
  const double db = delta - Rf;
  const double HA = std::sqrt(l * l + db * db - Rf * Rf);
  return 2.0 * std::atan((-2.0 * HA + l) / (2.0 * Rf - delta));  // (5.11) as printed
}

double modelContactArea(double delta, double Rf, double l) {
  const double s = Rf * std::sin(contactAngle(delta, Rf, l));
  return std::numbers::pi * s * s;  // (5.5)
}

static Fyd2Model readFyd2Model(const yaml::Field& root);
Fyd2Model loadFyd2Model(const std::string& path) { return yaml::readWhole(yaml::loadFile(path), readFyd2Model); }
Fyd2Model parseFyd2Model(const std::string& yaml_text, const std::string& source) {
  return yaml::readWhole(yaml::loadString(yaml_text, source), readFyd2Model);
}

static Fyd2Model readFyd2Model(const yaml::Field& root) {
  Fyd2Model m;
  const auto fab = root["fabric"];
  const auto st = fab["stretch_deg"].asVector();
  const auto la = fab["lambda_N_per_mm2"].asVector(int(st.size()));
  if (st.size() < 2) throw InputError(fab["stretch_deg"].path, "needs at least 2 positions");
  for (int i = 0; i < st.size(); ++i) {
    if (i > 0 && !(st[i] > st[i - 1])) throw InputError(fab["stretch_deg"][i].path, "must increase, got " + showValue(st[i]));
    if (i > 0 && !(la[i] > la[i - 1])) throw InputError(fab["lambda_N_per_mm2"][i].path, "must increase, got " + showValue(la[i]));
    if (!(la[i] > 0.0)) throw InputError(fab["lambda_N_per_mm2"][i].path, "must be > 0, got " + showValue(la[i]));
    m.lambda.x.push_back(st[i] * kDeg);
    m.lambda.y.push_back(la[i] * 1e6);  // N/mm^2 -> N/m^2
  }
  m.plant_mismatch = fab["plant_mismatch"].asDouble();
  const auto c = root["contact"];
  m.finger_radius = c["finger_radius_mm"].asPositive() * 1e-3;
  m.half_length = c["half_length_mm"].asPositive() * 1e-3;
  m.area_correction = c["area_correction"].asPositive();
  const auto mo = root["motors"];
  m.inertia = mo["inertia_kg_m2"].asPositive();
  m.damping = mo["damping_N_m_s_per_rad"].asNonNegative();
  m.stall_torque = mo["stall_torque_N_m"].asPositive();
  m.no_load_speed = mo["no_load_speed_rad_per_s"].asPositive();
  m.pulley_radius = mo["pulley_radius_mm"].asPositive() * 1e-3;
  m.spring_K = mo["spring_K_N_per_m2"].asNonNegative();
  m.board_rate = mo["board_rate_hz"].asPositive();
  m.position_kp = mo["position_kp_N_m_per_rad"].asPositive();
  m.position_kd = mo["position_kd_N_m_s_per_rad"].asNonNegative();
  m.encoder_bits = mo["encoder_bits"].asInt();
  if (m.encoder_bits < 4 || m.encoder_bits > 24) throw InputError(mo["encoder_bits"].path, "must be in 4..24, got " + showValue(m.encoder_bits));
  m.stretch_min = mo["stretch_min_deg"].asDouble() * kDeg;
  m.stretch_max = mo["stretch_max_deg"].asDouble() * kDeg;
  if (!(m.stretch_max > m.stretch_min)) throw InputError(mo["stretch_max_deg"].path, "must exceed stretch_min_deg");
  m.max_stretch_rate = mo["max_stretch_rate_deg_per_s"].asPositive() * kDeg;
  const auto lc = root["load_cell"];
  m.load_cell_range = lc["range_N"].asPositive();
  m.load_cell_noise = lc["noise_std_N"].asNonNegative();
  m.load_cell_rate = lc["rate_hz"].asPositive();
  m.silent_timeout = lc["silent_timeout_s"].asPositive();
  m.contact_force = lc.has("contact_force_N") ? lc["contact_force_N"].asNonNegative() : 5.0 * m.load_cell_noise;
  const auto cam = root["camera"];
  m.frame_rate = cam["frame_rate_hz"].asPositive();
  m.camera_latency = cam["latency_s"].asNonNegative();
  m.sim_width = cam["sim_width_px"].asInt();
  m.sim_height = cam["sim_height_px"].asInt();
  if (m.sim_width < 32 || m.sim_height < 32) throw InputError(cam["sim_width_px"].path, "frames must be at least 32x32");
  m.frame_area = cam["frame_area_mm2"].asPositive() * 1e-6;
  m.camera_noise = cam["noise_std"].asNonNegative();
  const auto f = root["finger"];
  m.finger_speed = f["speed_mm_per_s"].asPositive() * 1e-3;
  m.finger_max_force = f["max_force_N"].asPositive();
  m.finger_max_depth = f["max_depth_mm"].asPositive() * 1e-3;
  m.hold = f["hold_s"].asNonNegative();
  m.pause = f["pause_s"].asNonNegative();
  const auto sp = root["specimens"];
  m.xi_specimen1 = sp["specimen1_xi_N_per_mm4"].asPositive() * 1e12;
  m.xi_specimen2 = sp["specimen2_xi_N_per_mm4"].asPositive() * 1e12;
  const auto ct = root["control"];
  m.thesis_rate = ct["thesis_rate_hz"].asPositive();
  m.improved_rate = ct["improved_rate_hz"].asPositive();
  m.sigma_ref = ct["stiffness_reference_N_per_mm"].asPositive() * 1e3;
  m.stiffness_P = ct["stiffness_P"].asDouble();
  m.stiffness_I = ct["stiffness_I"].asDouble();
  m.fa_P = ct["fa_P"].asDouble();
  m.fa_I = ct["fa_I"].asDouble();
  m.stiffness_eval_min_depth = ct["stiffness_eval_min_depth_mm"].asNonNegative() * 1e-3;
  m.settle = ct["settle_s"].asNonNegative();
  const auto fr = ct["fa_eval_force_N"].asInterval();
  m.fa_force_lo = fr[0], m.fa_force_hi = fr[1];
  m.improved_lead = ct["improved_lead_s"].asNonNegative();
  m.improved_trim_gain = ct["improved_trim_gain_per_s"].asNonNegative();
  m.improved_kappa_gain = ct["improved_kappa_gain"].asPositive();
  if (m.improved_kappa_gain > 1.0) throw InputError(ct["improved_kappa_gain"].path, "must be <= 1, got " + showValue(m.improved_kappa_gain));
  return m;
}

Fyd2Model defaultFyd2Model() { return loadFyd2Model(findModel("softness/fyd2.yaml").string()); }

}  // namespace bioaware::softness
