// Fault-matrix harness (test support): the runtime's FYD-2 device (thesis and improved loops,
// stiffness and F(A), behind the safety supervisor) and FYD device (crown drive behind its
// guard), ticked through each fault kind on their sensors: they must stop the motors and say
// why, or ride the fault out. The same tick drives the real board.
#pragma once

#include <string>
#include <vector>

#include "bioaware/runtime/device.hpp"
#include "bioaware/runtime/fyd2_controllers.hpp"
#include "bioaware/softness/fyd2_safety.hpp"
#include "bioaware/softness/fyd_guard.hpp"
#include "outcome.hpp"

namespace bioaware::faults {

/// One FYD-2 loop of the matrix: a controller family on a tracking mode.
struct Fyd2Loop {
  runtime::Fyd2ControllerFamily family;
  runtime::ControlMode mode;
};
/// "FYD-2 thesis stiffness loop", ...
std::string toString(const Fyd2Loop& loop);
/// The four loops: thesis and improved, stiffness and F(A).
const std::vector<Fyd2Loop>& fyd2Loops();

/// The matrix's fault of each kind on `channel` from `start_s` for `duration_s`: drop every
/// sample, freeze, spikes of `spike` (channel units) on 5 % of the samples, NaN, a 30 ms
/// delay, disconnect, the clock 0.25 s backwards for good.
Fault deviceFault(FaultKind kind, const std::string& channel, double start_s, double duration_s, double spike);

struct Fyd2FaultRun {
  std::vector<double> t_s, command_rad, stretch_true_rad, force_true_N;
  softness::SafetyStatus status = softness::SafetyStatus::Ok;
  double stopped_at_s = -1.0;  ///< when the supervisor left ok (-1: never)
  bool commands_finite = true, commands_in_range = true;
};

/// A press to 60 % of the subject's force (felt as the true force) and a hold, on the simulated
/// FYD-2 (frames not rendered) through runtime::Fyd2Device::tick with `loop`'s controller, the
/// plan applied to the simulator's readings.
Fyd2FaultRun runFyd2UnderFaults(const Fyd2Loop& loop, const FaultPlan& plan, double duration_s = 3.0);

struct FydFaultRun {
  std::vector<double> t_s, position_m, reference_m;
  std::vector<int> drive;  ///< the level applied to the motor, -1, 0, 1
  softness::CrownStatus status = softness::CrownStatus::Ok;
  double stopped_at_s = -1.0;
};

/// The runtime's FYD device with its crown following P0 + 4 mm sin(2 pi 0.1 t) (P0 its
/// starting Initialization, as a stiffness reference each tick), the plan on channel
/// "crown_position_m".
FydFaultRun runFydUnderFaults(const FaultPlan& plan, double duration_s = 2.5);

/// The status each stopping fault must produce (tolerated kinds: ok).
softness::SafetyStatus expectedFyd2Status(FaultKind kind);
softness::CrownStatus expectedCrownStatus(FaultKind kind);

std::vector<FaultOutcome> softnessFaultMatrix();

}  // namespace bioaware::faults
