// FYD-2 loops and the FYD crown drive under injected sensor faults.
#include "bioaware/faults/softness_faults.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>

namespace bioaware::faults {

using namespace softness;

const char* toString(Fyd2Loop loop) {
  switch (loop) {
    case Fyd2Loop::ThesisStiffness: return "FYD-2 thesis stiffness loop";
    case Fyd2Loop::ImprovedStiffness: return "FYD-2 improved stiffness loop";
    case Fyd2Loop::ThesisFa: return "FYD-2 thesis F(A) loop";
    case Fyd2Loop::ImprovedFa: return "FYD-2 improved F(A) loop";
  }
  return "unknown";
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
    case FaultKind::Disconnect: return SafetyStatus::load_cell_silent;
    case FaultKind::Freeze: return SafetyStatus::load_cell_frozen;
    case FaultKind::Spike: return SafetyStatus::load_cell_out_of_range;
    default: return SafetyStatus::ok;
  }
}

CrownStatus expectedCrownStatus(FaultKind kind) {
  switch (kind) {
    case FaultKind::Drop:
    case FaultKind::Disconnect: return CrownStatus::pot_silent;
    case FaultKind::NaN: return CrownStatus::pot_non_finite;
    case FaultKind::Freeze: return CrownStatus::pot_frozen;
    case FaultKind::Spike: return CrownStatus::pot_out_of_range;
    default: return CrownStatus::ok;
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

Fyd2FaultRun runFyd2UnderFaults(Fyd2Loop loop, const FaultPlan& plan, double duration_s) {
  const Fyd2Model& m = fyd2();
  std::unique_ptr<Fyd2Controller> ctl;
  switch (loop) {
    case Fyd2Loop::ThesisStiffness: ctl = std::make_unique<ThesisStiffnessController>(m, m.sigma_ref); break;
    case Fyd2Loop::ImprovedStiffness:
      ctl = std::make_unique<ImprovedStiffnessController>(m, m.sigma_ref, m.improved_lead, m.improved_trim_gain);
      break;
    case Fyd2Loop::ThesisFa: ctl = std::make_unique<ThesisFaController>(m, m.xi_specimen1); break;
    case Fyd2Loop::ImprovedFa:
      ctl = std::make_unique<ImprovedFaController>(m, m.xi_specimen1, m.improved_lead, m.improved_kappa_gain);
      break;
  }
  Fyd2Simulator sim(m, 3, false);
  if (!plan.empty()) sim.setFaultPlan(plan);
  SafetySupervisor safety(m);
  const double dt = sim.dt();
  const int ctl_every = std::max(1, int(std::lround(ctl->period() / dt)));
  const long n = long(std::ceil(duration_s / dt));
  Fyd2FaultRun out;
  double depth = -2e-3;
  bool holding = false;
  Fyd2Reading r = sim.tick();
  double request = r.stretch_measured;
  for (long k = 0; k < n; ++k) {
    // The subject presses until they feel 60 % of their force, then holds (the true force).
    if (!holding) depth += m.finger_speed * dt;
    if (sim.truth().force >= 0.6 * m.finger_max_force) holding = true;
    sim.setFingerDepth(depth);
    if (k % ctl_every == 0) request = ctl->step(r);
    const double cmd = safety.filter(request, r, dt);
    const double t = (k + 1) * dt;
    if (!std::isfinite(cmd)) out.commands_finite = false;
    if (!(cmd >= m.stretch_min && cmd <= m.stretch_max)) out.commands_in_range = false;
    if (safety.status() != SafetyStatus::ok && out.stopped_at_s < 0.0) out.stopped_at_s = t;
    sim.commandStretch(cmd);
    r = sim.tick();
    out.t_s.push_back(t);
    out.command_rad.push_back(cmd);
    out.stretch_true_rad.push_back(0.5 * (sim.truth().theta1 - sim.truth().theta2));
    out.force_true_N.push_back(sim.truth().force);
  }
  out.status = safety.status();
  return out;
}

FydFaultRun runFydUnderFaults(const FaultPlan& plan, bool guarded, double duration_s) {
  const FydModel& m = fyd();
  FaultInjector inj(plan, {"crown_position_m"}, 1.0 / m.rate);
  CrownController comparator(m, true);
  CrownGuard guard(m);
  std::mt19937_64 rng(5);
  CrownState x;
  x.position = 15e-3;
  const double dt = 1.0 / m.rate;
  const long n = long(std::ceil(duration_s / dt));
  FydFaultRun out;
  double p = x.position;
  for (long k = 0; k < n; ++k) {
    const double t = k * dt;
    const double ref = 15e-3 + 4e-3 * std::sin(2.0 * std::numbers::pi * 0.1 * t);
    double v = potentiometer(m, x.position, rng);
    const FaultEffect e = inj.apply(t, &v);
    if (e.deliver) p = v;  // a missing sample leaves the last reading in the ADC register
    int s = comparator.step(ref, p);
    if (guarded) s = guard.filter(s, p, e.deliver, dt);
    if (guard.status() != CrownStatus::ok && out.stopped_at_s < 0.0) out.stopped_at_s = t;
    crownStep(m, x, s, dt);
    out.t_s.push_back(t);
    out.position_m.push_back(x.position);
    out.reference_m.push_back(ref);
    out.drive.push_back(s);
  }
  out.status = guard.status();
  return out;
}

std::vector<FaultOutcome> softnessFaultMatrix() {
  std::vector<FaultOutcome> rows;
  const double start = 1.5, length = 0.3;
  const Fyd2Model& m = fyd2();
  for (auto loop : {Fyd2Loop::ThesisStiffness, Fyd2Loop::ImprovedStiffness, Fyd2Loop::ThesisFa, Fyd2Loop::ImprovedFa}) {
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
      if (want == SafetyStatus::ok) {
        o.survived = safe && r.status == SafetyStatus::ok;
        d << "rode it out, status " << o.status;
      } else {
        o.survived = safe && r.status == want && held && r.stopped_at_s >= start &&
                     r.stopped_at_s <= start + length;
        d << "stopped " << (r.stopped_at_s - start) * 1e3 << " ms after the fault began (" << o.status
          << "), command " << (held ? "held" : "NOT held");
      }
      (void)m;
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
    if (want == CrownStatus::ok) {
      o.survived = r.status == CrownStatus::ok && worst < 1e-3;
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
