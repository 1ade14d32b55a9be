// Fault plans: checked loading and the seeded, allocation-free injector.
#include "bioaware/core/fault_plan.hpp"

#include <cmath>
#include <set>

#include "bioaware/core/error.hpp"
#include "bioaware/core/yaml.hpp"

namespace bioaware {

namespace {
constexpr std::pair<FaultKind, const char*> kNames[] = {
    {FaultKind::Drop, "drop"},   {FaultKind::Freeze, "freeze"},         {FaultKind::Spike, "spike"},
    {FaultKind::NaN, "nan"},     {FaultKind::Delay, "delay"},           {FaultKind::Disconnect, "disconnect"},
    {FaultKind::ClockJump, "clock_jump"}};

bool perChannel(FaultKind k) {
  return k == FaultKind::Freeze || k == FaultKind::Spike || k == FaultKind::NaN || k == FaultKind::Delay;
}
}  // namespace

const char* toString(FaultKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

bool faultKindFromName(const std::string& name, FaultKind& kind) {
  for (const auto& [k, n] : kNames) {
    if (name == n) {
      kind = k;
      return true;
    }
  }
  return false;
}

const std::array<FaultKind, 7>& allFaultKinds() {
  static const std::array<FaultKind, 7> kinds = {FaultKind::Drop,  FaultKind::Freeze,     FaultKind::Spike,
                                                 FaultKind::NaN,   FaultKind::Delay,      FaultKind::Disconnect,
                                                 FaultKind::ClockJump};
  return kinds;
}

namespace {

FaultPlan readFaultPlan(const yaml::Field& root) {
  FaultPlan plan;
  if (!root.node.IsMap()) throw InputError(root.path, "expected a map with 'faults'");
  for (auto it = root.node.begin(); it != root.node.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (key != "seed" && key != "faults") throw InputError(root.path + "." + key, "unknown key (expected seed, faults)");
  }
  if (root.has("seed")) {
    const double s = root["seed"].asNonNegative();
    if (s != std::floor(s) || s > 9.0e15) throw InputError(root.path + ".seed", "must be an integer >= 0, got " + showValue(s));
    plan.seed = static_cast<std::uint64_t>(s);
  }
  const auto list = root["faults"];
  static const std::set<std::string> keys = {"kind", "channel", "start_s", "duration_s", "magnitude", "probability"};
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto f = list[i];
    if (!f.node.IsMap()) throw InputError(f.path, "expected a map");
    for (auto it = f.node.begin(); it != f.node.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (!keys.count(key)) {
        throw InputError(f.path + "." + key,
                         "unknown key (expected kind, channel, start_s, duration_s, magnitude, probability)");
      }
    }
    Fault fault;
    const std::string kind = f["kind"].asString();
    if (!faultKindFromName(kind, fault.kind)) {
      throw InputError(f.path + ".kind", "expected drop, freeze, spike, nan, delay, disconnect or clock_jump, got " +
                                             showValue(kind));
    }
    if (f.has("channel")) fault.channel = f["channel"].asString();
    if (fault.channel.empty()) throw InputError(f.path + ".channel", "must not be empty (\"*\" = every channel)");
    fault.start_s = f["start_s"].asNonNegative();
    if (f.has("duration_s")) fault.duration_s = f["duration_s"].asPositive();
    const bool needs_magnitude =
        fault.kind == FaultKind::Spike || fault.kind == FaultKind::Delay || fault.kind == FaultKind::ClockJump;
    if (needs_magnitude) {
      fault.magnitude = fault.kind == FaultKind::Delay ? f["magnitude"].asPositive() : f["magnitude"].asDouble();
      if (fault.magnitude == 0.0) throw InputError(f.path + ".magnitude", "must not be 0");
    } else if (f.has("magnitude")) {
      throw InputError(f.path + ".magnitude", std::string("has no meaning for ") + kind);
    }
    if (f.has("probability")) {
      if (fault.kind != FaultKind::Drop && fault.kind != FaultKind::Spike) {
        throw InputError(f.path + ".probability", std::string("has no meaning for ") + kind);
      }
      fault.probability = f["probability"].asPositive();
      if (fault.probability > 1.0) {
        throw InputError(f.path + ".probability", "must be in (0, 1], got " + showValue(fault.probability));
      }
    }
    plan.faults.push_back(fault);
  }
  return plan;
}

}  // namespace

FaultPlan parseFaultPlan(const std::string& yaml_text, const std::string& source) {
  return readFaultPlan(yaml::loadString(yaml_text, source));
}

FaultPlan loadFaultPlan(const std::string& path) { return readFaultPlan(yaml::loadFile(path)); }

FaultInjector::FaultInjector(const FaultPlan& plan, const std::vector<std::string>& channels, double T)
    : n_(static_cast<int>(channels.size())), state_(plan.seed) {
  if (channels.empty() || channels.size() > kMaxChannels) {
    throw InputError("channels", "a device has 1 to 8 channels, got " + std::to_string(channels.size()));
  }
  if (!(T > 0.0) || !std::isfinite(T)) throw InputError("sample_time_s", "must be > 0, got " + showValue(T));
  if (plan.faults.size() > kMaxFaults) {
    throw InputError("faults", "at most " + std::to_string(kMaxFaults) + " faults, got " + std::to_string(plan.faults.size()));
  }
  bool delay = false;
  for (std::size_t i = 0; i < plan.faults.size(); ++i) {
    const Fault& f = plan.faults[i];
    Active a;
    a.fault = f;
    const std::string field = "faults[" + std::to_string(i) + "].channel";
    if (!perChannel(f.kind) || f.channel == "*") {
      a.mask = (1u << n_) - 1u;
    } else {
      for (int c = 0; c < n_; ++c) {
        if (channels[c] == f.channel) a.mask = 1u << c;
      }
      if (!a.mask) {
        std::string names;
        for (const auto& c : channels) {
          if (!names.empty()) names += ", ";
          names += c;
        }
        throw InputError(field, "this device has no channel " + showValue(f.channel) + " (it has " + names + ")");
      }
    }
    if (f.kind == FaultKind::Delay) {
      a.delay_samples = static_cast<int>(std::lround(f.magnitude / T));
      if (a.delay_samples < 1 || a.delay_samples >= kDelayHistory) {
        throw InputError("faults[" + std::to_string(i) + "].magnitude",
                         "a delay of 1 to " + std::to_string(kDelayHistory - 1) + " samples, got " +
                             showValue(f.magnitude) + " s");
      }
      delay = true;
    }
    faults_.push_back(a);
  }
  if (delay) history_.resize(kDelayHistory);
}

double FaultInjector::uniform() noexcept {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

FaultEffect FaultInjector::apply(double t, double* v) noexcept {
  FaultEffect e;
  e.t_s = t;
  if (!history_.empty()) {
    auto& slot = history_[static_cast<std::size_t>(count_ % kDelayHistory)];
    for (int c = 0; c < n_; ++c) slot[c] = v[c];
  }
  // Values first (delay before the others so that they act on the lagged value).
  for (auto& a : faults_) {
    const Fault& f = a.fault;
    const bool on = f.activeAt(t);
    if (f.kind == FaultKind::Freeze && !on) a.frozen = false;
    if (!on) continue;
    switch (f.kind) {
      case FaultKind::Delay: {
        const long back = std::min<long>(a.delay_samples, count_);
        const auto& old = history_[static_cast<std::size_t>((count_ - back) % kDelayHistory)];
        for (int c = 0; c < n_; ++c) {
          if (a.mask & (1u << c)) v[c] = old[c];
        }
        e.active |= 1u << int(f.kind);
        break;
      }
      default: break;
    }
  }
  for (auto& a : faults_) {
    const Fault& f = a.fault;
    if (!f.activeAt(t)) continue;
    switch (f.kind) {
      case FaultKind::Freeze:
        if (!a.frozen) {
          for (int c = 0; c < n_; ++c) a.held[c] = v[c];
          a.frozen = true;
        }
        for (int c = 0; c < n_; ++c) {
          if (a.mask & (1u << c)) v[c] = a.held[c];
        }
        e.active |= 1u << int(f.kind);
        break;
      case FaultKind::Spike:
        if (f.probability >= 1.0 || uniform() < f.probability) {
          for (int c = 0; c < n_; ++c) {
            if (a.mask & (1u << c)) v[c] += f.magnitude;
          }
          e.active |= 1u << int(f.kind);
        }
        break;
      case FaultKind::NaN:
        for (int c = 0; c < n_; ++c) {
          if (a.mask & (1u << c)) v[c] = std::numeric_limits<double>::quiet_NaN();
        }
        e.active |= 1u << int(f.kind);
        break;
      case FaultKind::Drop:
        if (f.probability >= 1.0 || uniform() < f.probability) {
          e.deliver = false;
          e.active |= 1u << int(f.kind);
        }
        break;
      case FaultKind::Disconnect:
        e.deliver = false;
        e.disconnected = true;
        e.active |= 1u << int(f.kind);
        break;
      case FaultKind::ClockJump:
        e.t_s += f.magnitude;
        e.active |= 1u << int(f.kind);
        break;
      case FaultKind::Delay: break;
    }
  }
  ++count_;
  if (e.active) ++affected_;
  return e;
}

}  // namespace bioaware
