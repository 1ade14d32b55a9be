// The command language: message validation into Commands, and the replies' JSON.
#include "bioaware/runtime/command_language.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "bioaware/core/error.hpp"
#include "bioaware/core/limits.hpp"

namespace bioaware::runtime {

namespace {

constexpr double kCommandDeg = 180.0 / std::numbers::pi;

double commandNumber(const Json& j, const std::string& key) {
  const Json& v = j.at(key);
  if (!v.is_number()) throw InputError(key, "must be a number, got " + showValue(v.dump()));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw InputError(key, "must be finite, got " + showValue(v.dump()));
  return x;
}

void commandKeys(const Json& j, const std::set<std::string>& allowed, const std::string& type) {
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

CommandMessage parseCommand(const std::string& text, const CommandContext& ctx) {
  if (text.size() > ctx.max_bytes)
    throw InputError("message", "too large: " + std::to_string(text.size()) + " bytes > " + std::to_string(ctx.max_bytes));
  Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded()) throw InputError("message", "not valid JSON");
  if (!j.is_object()) throw InputError("message", "must be a JSON object");
  if (!j.contains("type") || !j["type"].is_string()) throw InputError("type", "missing or not a string");
  const std::string type = j["type"].get<std::string>();
  CommandMessage m;
  m.type = type;
  if (j.contains("id")) {
    const Json& id = j["id"];
    if (!id.is_number_integer() || id.get<long long>() < 0 || id.get<long long>() > 0x7fffffffLL)
      throw InputError("id", "must be an integer in 0..2147483647, got " + showValue(id.dump()));
    m.command.id = std::uint32_t(id.get<long long>());
  }
  if (j.contains("token") && !j["token"].is_string()) throw InputError("token", "must be a string");
  Command& c = m.command;
  if (type == "ping") {
    commandKeys(j, {}, type);
    m.kind = CommandMessage::Kind::Ping;
    return m;
  }
  if (type == "stop") {
    commandKeys(j, {}, type);  // stop needs no token: stopping is always allowed
    c.type = Command::Type::Stop;
    return m;
  }
  // Every other message controls the device: the token when one is set.
  if (!ctx.token.empty()) {
    if (!j.contains("token")) throw InputError("token", "required by this server (bound beyond loopback)");
    if (!sameToken(j["token"].get<std::string>(), ctx.token)) throw InputError("token", "does not match");
  }
  for (const std::string& e : ctx.extensions) {
    if (type != e) continue;
    m.kind = CommandMessage::Kind::Extension;
    m.body = std::move(j);
    return m;
  }
  if (type == "hand") {
    commandKeys(j, {"closure_percent"}, type);
    m.kind = CommandMessage::Kind::Hand;
    m.closure_percent = commandNumber(j, "closure_percent");
    return m;
  }
  if (type == "start" || type == "reset") {
    commandKeys(j, {}, type);
    c.type = type == "start" ? Command::Type::Start : Command::Type::Reset;
  } else if (type == "configure") {
    commandKeys(j, {"specimen", "stiffness_N_per_mm", "xi_N_per_mm4"}, type);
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
      c.value_SI = commandNumber(j, "stiffness_N_per_mm") * 1e3;  // N/mm -> N/m
    } else {
      c.mode = ControlMode::Fa;
      c.value_SI = commandNumber(j, "xi_N_per_mm4") * 1e12;  // N/mm^4 -> N/m^4
    }
  } else if (type == "press") {
    commandKeys(j, {"force_N", "count"}, type);
    c.type = Command::Type::Press;
    c.value_SI = j.contains("force_N") ? commandNumber(j, "force_N") : std::numeric_limits<double>::quiet_NaN();  // NaN: the finger's maximum
    if (j.contains("count")) {
      const Json& n = j["count"];
      if (!n.is_number_integer()) throw InputError("count", "must be an integer, got " + showValue(n.dump()));
      const long long v = n.get<long long>();
      c.count = v < -1000000 || v > 1000000 ? -1 : int(v);  // the loop refuses beyond 1..100
    }
  } else if (type == "manual") {
    commandKeys(j, {"stretch_deg"}, type);
    c.type = Command::Type::Manual;
    c.value_SI = commandNumber(j, "stretch_deg") / kCommandDeg;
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

Json replyJson(const CommandReply& r, const DeviceLimits& l) {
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
      out["reason"] = beyondLimits("stretch", r.value_SI * kCommandDeg, {l.stretch_min_rad * kCommandDeg, l.stretch_max_rad * kCommandDeg}, "deg",
                                   "the characterization");
      break;
    default:
      break;
  }
  return out;
}

}  // namespace bioaware::runtime
