// The session configuration: top-level keys, the serial block (fyd2-board), the netft block,
// and the qbmove / softhand blocks of the qb devices.
#include "bioaware/runtime/session_config.hpp"

#include <chrono>
#include <cmath>
#include <set>

#include "bioaware/core/error.hpp"
#include "bioaware/core/yaml.hpp"

namespace bioaware::runtime {
namespace {

std::string sessionOneOf(const yaml::Field& f, const std::set<std::string>& values) {
  const std::string v = f.asString();
  if (!values.count(v)) {
    std::string known;
    for (const auto& k : values) known += (known.empty() ? "" : " | ") + k;
    throw InputError(f.path, "must be " + known + ", got " + showValue(v));
  }
  return v;
}

int intIn(const yaml::Field& f, int lo, int hi, const std::string& what) {
  const int v = f.asInt();
  if (v < lo || v > hi) throw InputError(f.path, "must be " + what + " " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + showValue(v));
  return v;
}

int standardBaud(const yaml::Field& f) {
  const int b = f.asInt();
  static const std::set<int> rates = {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600};
  if (!rates.count(b)) throw InputError(f.path, "must be one of 9600 .. 921600 (standard rates), got " + showValue(b));
  return b;
}

/// A qb device's block: port, baud, id, reply_timeout_ms, attempts (and the caller's extras).
void readQbLink(const yaml::Field& b, QbLinkConfig& link) {
  if (b.has("port")) link.port = b["port"].asString();
  if (b.has("baud")) link.baud = standardBaud(b["baud"]);
  if (b.has("id")) link.id = intIn(b["id"], 1, 255, "a device id");
  if (b.has("reply_timeout_ms")) link.reply_timeout_ms = intIn(b["reply_timeout_ms"], 1, 1000, "in");
  if (b.has("attempts")) link.attempts = intIn(b["attempts"], 1, 5, "in");
}

void readSessionConfig(const yaml::Field& root, SessionConfig& cfg) {
  root.onlyKeys({"device", "fyd2_model", "fyd_model", "vsa_model", "controller", "render_frames", "seed",
                  "max_clients", "rate_hz", "serial", "ft_sensor", "netft", "topic", "domain", "vsa", "qbmove",
                  "hand", "softhand", "hand_model", "realtime"});
  if (root.node.IsNull()) return;
  if (root.has("device")) cfg.device = sessionOneOf(root["device"], {"fyd2-sim", "fyd-sim", "fyd2-board"});
  if (root.has("fyd2_model")) cfg.fyd2_model = root["fyd2_model"].asString();
  if (root.has("fyd_model")) cfg.fyd_model = root["fyd_model"].asString();
  if (root.has("vsa_model")) cfg.vsa_model = root["vsa_model"].asString();
  if (root.has("controller")) cfg.improved = sessionOneOf(root["controller"], {"improved", "thesis"}) == "improved";
  if (root.has("render_frames")) cfg.render_frames = root["render_frames"].asBool();
  if (root.has("seed")) cfg.seed = std::uint64_t(root["seed"].asInt());
  if (root.has("max_clients")) cfg.max_clients = root["max_clients"].asInt();
  const bool board = cfg.device == "fyd2-board";
  if (root.has("rate_hz")) {
    if (!board) throw InputError(root["rate_hz"].path, "only with device fyd2-board (the simulations run at their model's rate)");
    const double r = root["rate_hz"].asDouble();
    if (!(r >= 1.0 && r <= 1000.0)) throw InputError(root["rate_hz"].path, "must be in 1..1000 Hz, got " + showValue(r));
    cfg.rate_hz = r;
  }
  if (root.has("realtime")) {
    const yaml::Field r = root["realtime"];
    r.onlyKeys({"enabled", "fifo_priority", "lock_memory", "spin_us"});
    if (r.has("enabled")) cfg.realtime.enabled = r["enabled"].asBool();
    if (r.has("fifo_priority")) cfg.realtime.fifo_priority = intIn(r["fifo_priority"], 1, 99, "a SCHED_FIFO priority");
    if (r.has("lock_memory")) cfg.realtime.lock_memory = r["lock_memory"].asBool();
    if (r.has("spin_us")) {
      // The simulations run their loop at 1 kHz; the board at rate_hz.
      const double period_us = 1e6 / (board ? cfg.rate_hz : 1000.0), us = r["spin_us"].asNonNegative();
      if (!(us < period_us))
        throw InputError(r["spin_us"].path, "must be below the loop's period of " + showValue(period_us) + " us, got " + showValue(us));
      cfg.realtime.spin_s = us * 1e-6;
    }
  }
  if (root.has("serial")) {
    const yaml::Field s = root["serial"];
    if (!board) throw InputError(s.path, "only with device fyd2-board, got device " + showValue(cfg.device));
    s.onlyKeys({"port", "baud", "reply_timeout_ms", "attempts", "motor_zero_counts"});
    if (s.has("port")) cfg.serial.device = s["port"].asString();
    if (s.has("baud")) cfg.serial.baud = standardBaud(s["baud"]);
    if (s.has("reply_timeout_ms")) cfg.serial.reply_timeout = std::chrono::milliseconds(intIn(s["reply_timeout_ms"], 1, 1000, "in"));
    if (s.has("attempts")) cfg.serial.attempts = intIn(s["attempts"], 1, 5, "in");
    if (s.has("motor_zero_counts")) {
      const auto z = s["motor_zero_counts"].asVector(2);
      for (int i = 0; i < 2; ++i) {
        // The range first: int() of a double beyond int's is undefined (found by fuzz_serve_config).
        if (!(std::abs(z[i]) <= 1e8) || z[i] != std::trunc(z[i]))
          throw InputError(s["motor_zero_counts"][std::size_t(i)].path, "must be an integer count, got " + showValue(z[i]));
        cfg.motor_zero_counts[std::size_t(i)] = int(z[i]);
      }
    }
  }
  if (board && cfg.serial.device.empty())
    throw InputError(root.path + "serial.port", "missing: device fyd2-board needs serial: {port: /dev/ttyUSB0}");
  if (root.has("ft_sensor")) cfg.ft_sensor = sessionOneOf(root["ft_sensor"], {"sim", "netft", "dds", "none"});
  if (root.has("netft")) {
    const yaml::Field n = root["netft"];
    if (cfg.ft_sensor != "netft") throw InputError(n.path, "only with ft_sensor: netft");
    n.onlyKeys({"host", "counts_per_force", "counts_per_torque", "timeout_ms", "min_force_N", "bias",
                 "sphere_radius_mm", "sphere_centre_mm"});
    if (n.has("host")) devices::parseHostPort(n["host"].asString(), n["host"].path, cfg.netft.netft);
    if (n.has("counts_per_force")) cfg.netft.netft.counts_per_N = n["counts_per_force"].asPositive();
    if (n.has("counts_per_torque")) cfg.netft.netft.counts_per_N_m = n["counts_per_torque"].asPositive();
    if (n.has("timeout_ms")) {
      const double t = n["timeout_ms"].asPositive();
      if (t > 1000.0) throw InputError(n["timeout_ms"].path, "must be in (0, 1000], got " + showValue(t));
      cfg.netft.netft.timeout_s = t * 1e-3;
    }
    if (n.has("min_force_N")) cfg.netft.min_force_N = n["min_force_N"].asNonNegative();
    if (n.has("bias")) cfg.netft.bias = n["bias"].asBool();
    if (n.has("sphere_radius_mm")) cfg.netft.sphere_radius_m = n["sphere_radius_mm"].asPositive() * 1e-3;
    if (n.has("sphere_centre_mm")) cfg.netft.sphere_centre_m = n["sphere_centre_mm"].asVector(3) * 1e-3;
  }
  if (cfg.ft_sensor == "netft" && !(root.has("netft") && root["netft"].has("host")))
    throw InputError(root.path + "netft.host", "missing: ft_sensor netft needs netft: {host: HOST[:PORT]}");
  if (root.has("topic")) {
    if (cfg.ft_sensor != "dds") throw InputError(root["topic"].path, "only with ft_sensor: dds");
    cfg.dds_topic = root["topic"].asString();
    const std::string& t = cfg.dds_topic;
    if (t.size() < 2 || t[0] != '/' || t.back() == '/')
      throw InputError(root["topic"].path, "must be an absolute ROS 2 topic name such as /bioaware/ft/wrench, got " + showValue(t));
  }
  if (root.has("domain")) {
    if (cfg.ft_sensor != "dds") throw InputError(root["domain"].path, "only with ft_sensor: dds");
    cfg.dds_domain = intIn(root["domain"], 0, 232, "a DDS domain id");
  }
  if (root.has("vsa")) cfg.vsa = sessionOneOf(root["vsa"], {"sim", "qbmove", "none"});
  if (root.has("qbmove")) {
    const yaml::Field q = root["qbmove"];
    if (cfg.vsa != "qbmove") throw InputError(q.path, "only with vsa: qbmove, got vsa " + showValue(cfg.vsa));
    q.onlyKeys({"port", "baud", "id", "reply_timeout_ms", "attempts", "excite"});
    readQbLink(q, cfg.qbmove);
    if (q.has("excite")) cfg.qbmove_excite = q["excite"].asBool();
  }
  if (cfg.vsa == "qbmove" && cfg.qbmove.port.empty())
    throw InputError(root.path + "qbmove.port", "missing: vsa qbmove needs qbmove: {port: /dev/ttyUSB0}");
  if (root.has("hand")) cfg.hand = sessionOneOf(root["hand"], {"none", "softhand"});
  if (root.has("softhand")) {
    const yaml::Field h = root["softhand"];
    if (cfg.hand != "softhand") throw InputError(h.path, "only with hand: softhand, got hand " + showValue(cfg.hand));
    h.onlyKeys({"port", "baud", "id", "reply_timeout_ms", "attempts"});
    readQbLink(h, cfg.softhand);
  }
  if (root.has("hand_model")) {
    if (cfg.hand != "softhand") throw InputError(root["hand_model"].path, "only with hand: softhand");
    cfg.hand_model = root["hand_model"].asString();
  }
  if (cfg.hand == "softhand" && cfg.softhand.port.empty())
    throw InputError(root.path + "softhand.port", "missing: hand softhand needs softhand: {port: /dev/ttyUSB0}");
}

}  // namespace

void loadSessionConfig(const std::string& path, SessionConfig& cfg) { readSessionConfig(yaml::loadFile(path), cfg); }

void parseSessionConfig(const std::string& yaml_text, const std::string& source, SessionConfig& cfg) {
  readSessionConfig(yaml::loadString(yaml_text, source), cfg);
}

}  // namespace bioaware::runtime
