// Fault-matrix harness (test support): the runtime's FYD-2 and FYD devices under sensor faults.
#include "softness_faults.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "bioaware/runtime/finger_press.hpp"
#include "bioaware/runtime/fyd2_device.hpp"
#include "bioaware/runtime/fyd_device.hpp"

namespace bioaware::faults {

using namespace softness;
using runtime::ControlMode;
using runtime::Fyd2ControllerFamily;

std::string toString(const Fyd2Loop& loop) {
  return std::string("FYD-2 ") + runtime::toString(loop.family) + " " +
         (loop.mode == ControlMode::Stiffness ? "stiffness" : "F(A)") + " loop";
}

const std::vector<Fyd2Loop>& fyd2Loops() {
  static const std::vector<Fyd2Loop> loops = {{Fyd2ControllerFamily::Thesis, ControlMode::Stiffness},
                                              {Fyd2ControllerFamily::Improved, ControlMode::Stiffness},
                                              {Fyd2ControllerFamily::Thesis, ControlMode::Fa},
                                              {Fyd2ControllerFamily::Improved, ControlMode::Fa}};
  return loops;
}

Fault deviceFault(FaultKind kind, const std::string& channel, double start_s, double duration_s, double spike) {
  Fault f;
  f.kind = kind;
  f.channel = channel;
  f.start_s = start_s;
  f.duration_s = duration_s;
  if (kind == FaultKind::Spike) f.magnitude = spike, f.probability = 0.05;
  if (kind == FaultKind::Delay) f.magnitude = 0.03;
  if (kind == FaultKind::ClockJump) f.magnitude = -0.25, f.duration_s = std::numeric_limits<double>::infinity();
  return f;
}

SafetyStatus expectedFyd2Status(FaultKind kind) {
  switch (kind) {
    case FaultKind::Drop:
    case FaultKind::NaN:
    case FaultKind::Disconnect: return SafetyStatus::LoadCellSilent;
    case FaultKind::Freeze: return SafetyStatus::LoadCellFrozen;
    case FaultKind::Spike: return SafetyStatus::LoadCellOutOfRange;
    default: return SafetyStatus::Ok;
  }
}

CrownStatus expectedCrownStatus(FaultKind kind) {
  switch (kind) {
    case FaultKind::Drop:
    case FaultKind::Disconnect: return CrownStatus::PotSilent;
    case FaultKind::NaN: return CrownStatus::PotNonFinite;
    case FaultKind::Freeze: return CrownStatus::PotFrozen;
    case FaultKind::Spike: return CrownStatus::PotOutOfRange;
    default: return CrownStatus::Ok;
  }
}

namespace {
const Fyd2Model& fyd2() {
  static const Fyd2Model m = defaultFyd2Model();
  return m;
}
const FydModel& fyd() {
  static const FydModel m = defaultFydModel();
  return m;
}
}  // namespace

Fyd2FaultRun runFyd2UnderFaults(const Fyd2Loop& loop, const FaultPlan& plan, double duration_s) {
  const Fyd2Model& m = fyd2();
  auto device = runtime::simulatedFyd2Device(m, loop.family, 3, false);
  auto& plant = static_cast<runtime::SimulatedFyd2Plant&>(device->plant());
  if (!plan.empty()) plant.simulator().setFaultPlan(plan);
  device->configure(loop.mode, loop.mode == ControlMode::Stiffness ? m.sigma_ref_N_per_m : m.xi_specimen1_N_per_m4);
  // The subject presses until they feel 60 % of their force, then holds for good.
  FingerSpec spec = m.finger;
  spec.hold_s = std::numeric_limits<double>::infinity();
  runtime::FingerPress finger(spec);
  finger.press(0.6 * m.finger.max_force_N, 1);
  const double dt = device->dt_s();
  const long n = long(std::ceil(duration_s / dt));
  Fyd2FaultRun out;
  runtime::DeviceReading r;
  for (long k = 0; k < n; ++k) {
    device->tick(true, finger.step(r.force_true_N, dt), r);
    const double t = (k + 1) * dt;
    const double cmd = r.stretch_cmd_rad;
    if (!std::isfinite(cmd)) out.commands_finite = false;
    if (!(cmd >= m.stretch_min_rad && cmd <= m.stretch_max_rad)) out.commands_in_range = false;
    if (device->safety() != 0 && out.stopped_at_s < 0.0) out.stopped_at_s = t;
    out.t_s.push_back(t);
    out.command_rad.push_back(cmd);
    out.stretch_true_rad.push_back(0.5 * (r.theta1_rad - r.theta2_rad));
    out.force_true_N.push_back(r.force_true_N);
  }
  out.status = SafetyStatus(device->safety());
  return out;
}

FydFaultRun runFydUnderFaults(const FaultPlan& plan, double duration_s) {
  const FydModel& m = fyd();
  runtime::FydDevice device(m, 5);
  device.setFaultPlan(plan);
  const double p0 = device.crown_m();
  const double dt = device.dt_s();
  const long n = long(std::ceil(duration_s / dt));
  FydFaultRun out;
  runtime::DeviceReading r;
  for (long k = 0; k < n; ++k) {
    const double t = k * dt;
    const double ref = p0 + 4e-3 * std::sin(2.0 * std::numbers::pi * 0.1 * t);
    device.configure(ControlMode::Stiffness, m.stiffness.at(ref));  // Initialization maps it back to ref
    device.tick(true, -2e-3, r);
    if (device.safety() != 0 && out.stopped_at_s < 0.0) out.stopped_at_s = t;
    out.t_s.push_back(t);
    out.position_m.push_back(device.crown_m());
    out.reference_m.push_back(r.crown_ref_m);
    out.drive.push_back(device.drive());
  }
  out.status = CrownStatus(device.safety());
  return out;
}

std::vector<FaultOutcome> softnessFaultMatrix() {
  std::vector<FaultOutcome> rows;
  const double start = 1.5, length = 0.3;
  for (const Fyd2Loop& loop : fyd2Loops()) {
    for (FaultKind kind : allFaultKinds()) {
      FaultPlan plan;
      plan.seed = 5;
      plan.faults = {deviceFault(kind, "force_N", start, length, 20.0)};
      const auto r = runFyd2UnderFaults(loop, plan);
      const SafetyStatus want = expectedFyd2Status(kind);
      FaultOutcome o;
      o.component = toString(loop);
      o.fault = kind;
      o.status = softness::toString(r.status);
      bool held = true;
      for (std::size_t k = 0; k < r.t_s.size(); ++k) {
        if (r.stopped_at_s >= 0.0 && r.t_s[k] > r.stopped_at_s && r.command_rad[k] != r.command_rad.back()) held = false;
      }
      const bool safe = r.commands_finite && r.commands_in_range;
      std::ostringstream d;
      d.precision(3);
      if (want == SafetyStatus::Ok) {
        o.survived = safe && r.status == SafetyStatus::Ok;
        d << "rode it out, status " << o.status;
      } else {
        o.survived = safe && r.status == want && held && r.stopped_at_s >= start &&
                     r.stopped_at_s <= start + length;
        d << "stopped " << (r.stopped_at_s - start) * 1e3 << " ms after the fault began (" << o.status
          << "), command " << (held ? "held" : "NOT held");
      }
      o.detail = d.str();
      rows.push_back(o);
    }
  }
  for (FaultKind kind : allFaultKinds()) {
    FaultPlan plan;
    plan.seed = 5;
    plan.faults = {deviceFault(kind, "crown_position_m", 1.0, 0.3, 0.05)};
    const auto r = runFydUnderFaults(plan);
    const CrownStatus want = expectedCrownStatus(kind);
    FaultOutcome o;
    o.component = "FYD crown drive + guard";
    o.fault = kind;
    o.status = softness::toString(r.status);
    bool off = true;
    double worst = 0.0;
    for (std::size_t k = 0; k < r.t_s.size(); ++k) {
      if (r.stopped_at_s >= 0.0 && r.t_s[k] > r.stopped_at_s && r.drive[k] != 0) off = false;
      if (r.t_s[k] >= 1.6) worst = std::max(worst, std::abs(r.position_m[k] - r.reference_m[k]));
    }
    std::ostringstream d;
    d.precision(3);
    if (want == CrownStatus::Ok) {
      o.survived = r.status == CrownStatus::Ok && worst < 1e-3;
      d << "rode it out, tracking error " << worst * 1e3 << " mm after";
    } else {
      o.survived = r.status == want && off && r.stopped_at_s >= 1.0 && r.stopped_at_s <= 1.3;
      d << "motor off " << (r.stopped_at_s - 1.0) * 1e3 << " ms after the fault began (" << o.status << ")";
    }
    o.detail = d.str();
    rows.push_back(o);
  }
  return rows;
}

}  // namespace bioaware::faults
