// The dashboard's messages: the command language with the Psychophysics page's, and the JSON
// the server sends.
#include "bioaware/server/protocol.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "bioaware/core/error.hpp"
#include "bioaware/core/limits.hpp"

namespace bioaware::server {

using namespace bioaware::runtime;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

}  // namespace

Message parseMessage(const std::string& text, const ProtocolContext& ctx) {
  runtime::CommandContext c;
  c.token = ctx.token;
  c.max_bytes = ctx.max_bytes;
  c.fyd = ctx.fyd;
  c.extensions = {"psy_start", "psy_answer"};
  runtime::CommandMessage r = runtime::parseCommand(text, c);
  Message m;
  m.command = r.command;
  m.specimen = r.specimen;
  m.closure_percent = r.closure_percent;
  switch (r.kind) {
    case runtime::CommandMessage::Kind::Command: m.kind = Message::Kind::Command; break;
    case runtime::CommandMessage::Kind::Ping: m.kind = Message::Kind::Ping; break;
    case runtime::CommandMessage::Kind::Hand: m.kind = Message::Kind::Hand; break;
    case runtime::CommandMessage::Kind::Extension:
      m.kind = Message::Kind::Psy;
      m.psy = parsePsychophysics(r.body, r.type);
      break;
  }
  return m;
}

Json helloJson(const DeviceLoop& loop, const softness::FydModel& fyd, bool token_required, const Json& devices) {
  const softness::Fyd2Model& m = loop.model();
  const DeviceLimits& l = loop.limits();
  Json lam_deg = Json::array(), lam = Json::array();
  for (std::size_t i = 0; i < m.lambda.x.size(); ++i) {
    lam_deg.push_back(m.lambda.x[i] * kDeg);
    lam.push_back(m.lambda.y[i] * 1e-6);
  }
  Json specimens = Json::array();
  for (const auto& s : fyd.specimens)
    specimens.push_back({{"name", s.name}, {"stiffness_N_per_mm", s.stiffness_N_per_m * 1e-3}, {"crown_mm", s.crown_m * 1e3}});
  Json crown = Json::array(), k = Json::array();
  for (std::size_t i = 0; i < fyd.stiffness.x.size(); ++i) {
    crown.push_back(fyd.stiffness.x[i] * 1e3);
    k.push_back(fyd.stiffness.y[i] * 1e-3);
  }
  return Json{
      {"type", "hello"},
      {"protocol", 1},
      {"token_required", token_required},
      {"device", devices.at(0)},
      {"devices", devices},
      {"fyd2", {{"stretch_deg", lam_deg}, {"lambda_N_per_mm2", lam},
                {"finger_radius_mm", m.finger_radius_m * 1e3}, {"half_length_mm", m.half_length_m * 1e3},
                {"area_correction", m.area_correction}, {"frame_area_mm2", m.frame_area_m2 * 1e6},
                {"fa_force_range_N", {m.fa_force_lo_N, m.fa_force_hi_N}},
                {"xi_specimens_N_per_mm4", {m.xi_specimen1_N_per_m4 * 1e-12, m.xi_specimen2_N_per_m4 * 1e-12}}}},
      {"fyd", {{"specimens", specimens}, {"crown_mm", crown}, {"stiffness_N_per_mm", k},
               {"indenter_radius_mm", fyd.indenter_radius_m * 1e3}}},
      {"limits", {{"stiffness_N_per_mm", {l.sigma_min_N_per_m * 1e-3, l.sigma_max_N_per_m * 1e-3}},
                  {"xi_N_per_mm4", {l.xi_min_N_per_m4 * 1e-12, l.xi_max_N_per_m4 * 1e-12}},
                  {"stretch_deg", {l.stretch_min_rad * kDeg, l.stretch_max_rad * kDeg}},
                  {"press_force_N", {0.05, l.force_max_N}},
                  {"finger_max_depth_mm", l.finger_max_depth_m * 1e3},
                  {"reference_depth_mm", l.reference_depth_m * 1e3}}},
  };
}

Json initializationJson(const softness::Fyd2Model& m, const softness::FydModel& fyd, ControlMode mode,
                        double reference, const std::string& specimen) {
  Json depth = Json::array(), stretch = Json::array(), lam = Json::array();
  for (int i = 1; i <= 15; ++i) {
    const double d = i * 1e-3;
    // Constant stiffness: lambda = sigma / (2 delta) (5.1); F(A): lambda* = xi (kappa A_mo)^2 / delta^2.
    const double a = m.area_correction * softness::modelContactArea(d, m.finger_radius_m, m.half_length_m);
    const double want = mode == ControlMode::Stiffness ? reference / (2.0 * d) : reference * a * a / (d * d);
    const double th = m.lambda.inverse(want);  // clamped to the characterized range
    depth.push_back(i);
    stretch.push_back(th * kDeg);
    lam.push_back(m.lambda.at(th) * 1e-6);
  }
  // The reference of the F(A) plane (fig. 5.9b), parametric in delta with A = kappa A_mo(delta):
  // stiffness mode F = sigma delta / 2 (lambda = sigma / (2 delta) in (5.1)); F(A) mode F = xi A^2.
  Json ref_a = Json::array(), ref_f = Json::array();
  for (int i = 1; i * 0.25e-3 <= m.finger.max_depth_m + 1e-12; ++i) {
    const double d = i * 0.25e-3;
    const double a = m.area_correction * softness::modelContactArea(d, m.finger_radius_m, m.half_length_m);
    const double f = mode == ControlMode::Stiffness ? 0.5 * reference * d : reference * a * a;
    if (f > m.load_cell_range_N) break;
    ref_a.push_back(a * 1e6);
    ref_f.push_back(f);
  }
  Json out{{"type", "init"}, {"mode", toString(mode)}, {"specimen", specimen},
           {"depth_mm", depth}, {"stretch_deg", stretch}, {"lambda_N_per_mm2", lam},
           {"reference_area_mm2", ref_a}, {"reference_force_N", ref_f}};
  if (mode == ControlMode::Stiffness) {
    out["stiffness_N_per_mm"] = reference * 1e-3;
    const Limits k = softness::fydStiffnessRange(fyd);
    if (k.contains(reference)) {
      const double p = softness::initializationCrown(fyd, reference);  // the FYD's P_ref
      out["crown_mm"] = p * 1e3;
      // F(A) slope of the FYD at that crown: k / (2 pi R) (ch. 4.1.3), N/mm^2.
      out["fa_slope_N_per_mm2"] = softness::fydForceFromArea(fyd, p, 1e-6);
    } else {
      // The FYD-2 may render it; the FYD's crown cannot: no crown shown as if it could.
      out["crown_mm"] = nullptr;
      out["fa_slope_N_per_mm2"] = nullptr;
      out["fyd_note"] = beyondLimits("stiffness", reference * 1e-3, {k.lo * 1e-3, k.hi * 1e-3}, "N/mm", "the FYD crown");
    }
  } else {
    out["xi_N_per_mm4"] = reference * 1e-12;
  }
  return out;
}

Json samplesJson(const std::vector<Sample>& batch, const Sample& last, const StreamStatus& st, const DeviceLoop& loop) {
  Json t = Json::array(), f = Json::array(), a = Json::array(), de = Json::array(), dt = Json::array(),
       sc = Json::array(), sm = Json::array(), m1 = Json::array(), m2 = Json::array(), k = Json::array(),
       pa = Json::array(), pf = Json::array(), per = Json::array(), cr = Json::array(), crr = Json::array();
  for (const Sample& s : batch) {
    t.push_back(s.t_s);
    f.push_back(s.force_N);
    a.push_back(s.area_m2 * 1e6);
    de.push_back(s.depth_est_m * 1e3);
    dt.push_back(s.depth_true_m * 1e3);
    sc.push_back(s.stretch_cmd_rad * kDeg);
    sm.push_back(s.stretch_measured_rad * kDeg);
    m1.push_back(s.theta1_rad * kDeg);
    m2.push_back(s.theta2_rad * kDeg);
    k.push_back(s.stiffness_true_N_per_m * 1e-3);
    per.push_back(s.period_s * 1e3);
    cr.push_back(s.crown_m * 1e3);
    crr.push_back(s.crown_ref_m * 1e3);
    if (s.pair) {
      pa.push_back(s.pair_area_m2 * 1e6);
      pf.push_back(s.pair_force_N);
    }
  }
  Json cone = nullptr;
  const double R = loop.device().info().cone_top_radius_m;
  if (last.area_m2 > 0.0 && last.depth_est_m > 0.0 && std::sqrt(last.area_m2 / std::numbers::pi) < R) {
    const auto c = softness::indentationCone(R, last.area_m2, last.depth_est_m);  // (4.2)-(4.6)
    cone = {{"R_mm", c.R_m * 1e3}, {"r_mm", c.r_m * 1e3}, {"i_mm", c.i_m * 1e3}, {"h_mm", c.h_m * 1e3}};
  }
  const auto mode = ControlMode(last.mode);
  Json ref;
  if (mode == ControlMode::Stiffness) ref = {{"stiffness_N_per_mm", last.reference_SI * 1e-3}};
  else if (mode == ControlMode::Fa) ref = {{"xi_N_per_mm4", last.reference_SI * 1e-12}};
  else ref = {{"stretch_deg", last.reference_SI * kDeg}};
  return Json{
      {"type", "samples"},
      {"t_s", t}, {"force_N", f}, {"area_mm2", a}, {"depth_est_mm", de}, {"depth_true_mm", dt},
      {"stretch_cmd_deg", sc}, {"stretch_measured_deg", sm}, {"motor1_deg", m1}, {"motor2_deg", m2},
      {"stiffness_true_N_per_mm", k}, {"period_ms", per}, {"crown_mm", cr}, {"crown_ref_mm", crr},
      {"pair_area_mm2", pa}, {"pair_force_N", pf},
      {"cone", cone},
      {"status", {{"state", toString(LoopState(last.state))}, {"mode", toString(mode)}, {"reference", ref},
                  {"safety", loop.safetyName(last.safety)},
                  {"presses", last.presses}, {"t_s", last.t_s},
                  {"loop_rate_Hz", st.rate_hz}, {"worst_period_ms", st.worst_period_s * 1e3},
                  {"worst_period_recent_ms", st.worst_recent_s * 1e3}, {"ticks", st.ticks},
                  {"recorded_samples", st.recorded}, {"record_dropped", st.record_dropped},
                  {"stream_dropped", st.stream_dropped}, {"clients", st.clients}}},
  };
}

}  // namespace bioaware::server
