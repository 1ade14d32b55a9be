// The FYD-2 controllers (thesis and improved, stiffness and F(A)) behind the safety
// supervisor, and the FYD crown drive behind its guard, run on the simulated devices
// through each fault kind: they must stop the motors and say why, or ride the fault out.
#pragma once

#include <string>
#include <vector>

#include "bioaware/faults/outcome.hpp"
#include "bioaware/softness/fyd2_session.hpp"
#include "bioaware/softness/fyd_guard.hpp"

namespace bioaware::faults {

enum class Fyd2Loop { ThesisStiffness, ImprovedStiffness, ThesisFa, ImprovedFa };
const char* toString(Fyd2Loop loop);

/// The matrix's fault of each kind on `channel` from `start_s` for `duration_s`: drop every
/// sample, freeze, spikes of `spike` (channel units) on 5 % of the samples, NaN, a 30 ms
/// delay, disconnect, the clock 0.25 s backwards for good.
Fault deviceFault(FaultKind kind, const std::string& channel, double start_s, double duration_s, double spike);

struct Fyd2FaultRun {
  std::vector<double> t_s, command_rad, stretch_true_rad, force_true_N;
  softness::SafetyStatus status = softness::SafetyStatus::ok;
  double stopped_at_s = -1.0;  ///< when the supervisor left ok (-1: never)
  bool commands_finite = true, commands_in_range = true;
};

/// A press to 60 % of the subject's force and a hold, on the simulated FYD-2 (frames not
/// rendered), `loop` behind the SafetySupervisor, the plan applied to the device's readings.
Fyd2FaultRun runFyd2UnderFaults(Fyd2Loop loop, const FaultPlan& plan, double duration_s = 3.0);

struct FydFaultRun {
  std::vector<double> t_s, position_m, reference_m;
  std::vector<int> drive;  ///< the level applied to the motor, -1, 0, 1
  softness::CrownStatus status = softness::CrownStatus::ok;
  double stopped_at_s = -1.0;
};

/// The crown following 15 mm + 4 mm sin(2 pi 0.1 t) with fig. 4.4's comparator (deadband),
/// the plan on channel "crown_position_m"; `guarded` false runs it without the CrownGuard.
FydFaultRun runFydUnderFaults(const FaultPlan& plan, bool guarded = true, double duration_s = 2.5);

/// The status each stopping fault must produce (tolerated kinds: ok).
softness::SafetyStatus expectedFyd2Status(FaultKind kind);
softness::CrownStatus expectedCrownStatus(FaultKind kind);

std::vector<FaultOutcome> softnessFaultMatrix();

}  // namespace bioaware::faults
