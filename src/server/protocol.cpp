// Message validation and the JSON the server sends.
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

double finiteNumber(const Json& j, const std::string& key) {
  const Json& v = j.at(key);
  if (!v.is_number()) throw InputError(key, "must be a number, got " + showValue(v.dump()));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw InputError(key, "must be finite, got " + showValue(v.dump()));
  return x;
}

void onlyKeys(const Json& j, const std::set<std::string>& allowed, const std::string& type) {
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!allowed.count(it.key()) && it.key() != "type" && it.key() != "id" && it.key() != "token")
      throw InputError(it.key(), "unknown field for a '" + type + "' message");
}

}  // namespace

bool sameToken(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

Message parseMessage(const std::string& text, const ProtocolContext& ctx) {
  if (text.size() > ctx.max_bytes)
    throw InputError("message", "too large: " + std::to_string(text.size()) + " bytes > " + std::to_string(ctx.max_bytes));
  Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError("message", "not valid JSON");
  if (!j.is_object()) throw InputError("message", "must be a JSON object");
  if (!j.contains("type") || !j["type"].is_string()) throw InputError("type", "missing or not a string");
  const std::string type = j["type"].get<std::string>();
  Message m;
  if (j.contains("id")) {
    const Json& id = j["id"];
    if (!id.is_number_integer() || id.get<long long>() < 0 || id.get<long long>() > 0x7fffffffLL)
      throw InputError("id", "must be an integer in 0..2147483647, got " + showValue(id.dump()));
    m.command.id = std::uint32_t(id.get<long long>());
  }
  if (j.contains("token") && !j["token"].is_string()) throw InputError("token", "must be a string");
  Command& c = m.command;
  if (type == "ping") {
    onlyKeys(j, {}, type);
    m.kind = Message::Kind::Ping;
    return m;
  }
  if (type == "stop") {
    onlyKeys(j, {}, type);  // stop needs no token: stopping is always allowed
    c.type = Command::Type::Stop;
    return m;
  }
  // Every other message controls the device: the token when one is set.
  if (!ctx.token.empty()) {
    if (!j.contains("token")) throw InputError("token", "required by this server (bound beyond loopback)");
    if (!sameToken(j["token"].get<std::string>(), ctx.token)) throw InputError("token", "does not match");
  }
  if (type == "psy_start" || type == "psy_answer") {
    m.kind = Message::Kind::Psy;
    m.psy = parsePsychophysics(j, type);
    return m;
  }
  if (type == "start" || type == "reset") {
    onlyKeys(j, {}, type);
    c.type = type == "start" ? Command::Type::Start : Command::Type::Reset;
  } else if (type == "configure") {
    onlyKeys(j, {"specimen", "stiffness_N_per_mm", "xi_N_per_mm4"}, type);
    const int n = int(j.contains("specimen")) + int(j.contains("stiffness_N_per_mm")) + int(j.contains("xi_N_per_mm4"));
    if (n != 1) throw InputError("configure", "needs exactly one of specimen, stiffness_N_per_mm, xi_N_per_mm4");
    c.type = Command::Type::Configure;
    if (j.contains("specimen")) {
      if (!j["specimen"].is_string()) throw InputError("specimen", "must be a string");
      const std::string name = j["specimen"].get<std::string>();
      const softness::FydSpecimen* found = nullptr;
      if (ctx.fyd)
        for (const auto& s : ctx.fyd->specimens)
          if (s.name == name) found = &s;
      if (!found) throw InputError("specimen", "unknown specimen " + showValue(name.substr(0, 32)) + " (SS1..SS5)");
      m.specimen = name;
      c.mode = ControlMode::Stiffness;
      c.value_SI = found->stiffness_N_per_m;
    } else if (j.contains("stiffness_N_per_mm")) {
      c.mode = ControlMode::Stiffness;
      c.value_SI = finiteNumber(j, "stiffness_N_per_mm") * 1e3;  // N/mm -> N/m
    } else {
      c.mode = ControlMode::Fa;
      c.value_SI = finiteNumber(j, "xi_N_per_mm4") * 1e12;  // N/mm^4 -> N/m^4
    }
  } else if (type == "press") {
    onlyKeys(j, {"force_N", "count"}, type);
    c.type = Command::Type::Press;
    c.value_SI = j.contains("force_N") ? finiteNumber(j, "force_N") : std::numeric_limits<double>::quiet_NaN();  // NaN: the finger's maximum
    if (j.contains("count")) {
      const Json& n = j["count"];
      if (!n.is_number_integer()) throw InputError("count", "must be an integer, got " + showValue(n.dump()));
      const long long v = n.get<long long>();
      c.count = v < -1000000 || v > 1000000 ? -1 : int(v);  // the loop refuses beyond 1..100
    }
  } else if (type == "manual") {
    onlyKeys(j, {"stretch_deg"}, type);
    c.type = Command::Type::Manual;
    c.value_SI = finiteNumber(j, "stretch_deg") / kDeg;
  } else {
    throw InputError("type", "unknown message type " + showValue(type.substr(0, 32)));
  }
  return m;
}

Json errorJson(const std::string& field, const std::string& problem) {
  return Json{{"type", "error"}, {"field", field}, {"error", problem}};
}

Json replyJson(const CommandReply& r) {
  return Json{{"type", "reply"}, {"id", r.id}, {"command", toString(r.type)}, {"accepted", r.accepted},
              {"reason", r.reason}};
}

Json replyJson(const CommandReply& r, const runtime::DeviceLimits& l) {
  Json out = replyJson(r);
  if (r.accepted || std::string(r.reason).find("beyond") == std::string::npos) return out;
  switch (r.type) {
    case Command::Type::Configure:
      if (r.mode == ControlMode::Stiffness)
        out["reason"] = beyondLimits("stiffness", r.value_SI * 1e-3, {l.sigma_min_N_per_m * 1e-3, l.sigma_max_N_per_m * 1e-3}, "N/mm", "the device");
      else if (r.mode == ControlMode::Fa)
        out["reason"] = beyondLimits("F(A) coefficient", r.value_SI * 1e-12, {l.xi_min_N_per_m4 * 1e-12, l.xi_max_N_per_m4 * 1e-12}, "N/mm^4", "the device");
      break;
    case Command::Type::Press:
      out["reason"] = beyondLimits("press force", std::isnan(r.value_SI) ? l.force_max_N : r.value_SI, {0.05, l.force_max_N}, "N", "the finger");
      break;
    case Command::Type::Manual:
      out["reason"] = beyondLimits("stretch", r.value_SI * kDeg, {l.stretch_min_rad * kDeg, l.stretch_max_rad * kDeg}, "deg",
                                   "the characterization");
      break;
    default:
      break;
  }
  return out;
}

Json deviceJson(const DeviceLoop& loop) {
  const DeviceInfo& d = loop.device().info();
  return Json{{"name", d.name}, {"kind", d.kind}, {"simulated", d.simulated}, {"controller", d.controller},
              {"link", d.link}, {"finger", d.finger}, {"camera", d.camera},
              {"cone_top_radius_mm", d.cone_top_radius_m * 1e3},
              {"loop_rate_target_Hz", loop.options().rate_hz}};
}

Json helloJson(const DeviceLoop& loop, const softness::FydModel& fyd, bool token_required) {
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
      {"device", deviceJson(loop)},
      {"devices", Json::array({deviceJson(loop)})},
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
