// The impedance observers (stiffness observer (3.28), link EKF (3.25)-(3.27), decoupled and
// combined observers) run on the simulated AwAS through each fault kind, scored against the
// same run without the fault.
#pragma once

#include <vector>

#include "outcome.hpp"
#include "bioaware/impedance/evaluation.hpp"

namespace bioaware::faults {

enum class ImpedanceComponent { StiffnessObserver, LinkEkf, Decoupled, Combined };
const char* toString(ImpedanceComponent c);

/// The fault of each kind used by the matrix: on the AwAS sensors from `start_s` for
/// `duration_s` (drop half the samples, freeze q, spikes of 0.1 rad on 2 % of the q samples,
/// NaN on every channel, q delayed 20 ms, disconnect, the clock 0.25 s backwards for good).
Fault impedanceFault(FaultKind kind, double start_s, double duration_s);

struct ImpedanceFaultRun {
  std::vector<double> t_s;        ///< true time of each delivered sample's estimate
  std::vector<double> error;      ///< worst relative error of the scored estimates (inf if not finite)
  std::vector<double> error_ref;  ///< the same without the fault, at the same true sample
  double band = 0.0;              ///< 1.5 x the fault-free worst error after the fault's end + 0.01
  double recovery_s = 0.0;        ///< last time above the band after the fault's end, minus that end
  bool finite = true;             ///< every estimate finite once the fault-free one is
  long rejected = 0, resyncs = 0; ///< samples the component refused, time-base restarts
};

/// Recovery bound used by the matrix (the tests assert it): back in the band within 2 s,
/// 4 s for the decoupled observer (its RLS forgets with lambda = 0.998: a 0.5 s memory, and
/// a frozen or delayed q teaches it a wrong model for the fault's length). The combined
/// observer does not meet it except for a clock jump: it diverges (docs/faults.md).
double impedanceRecoveryBound_s(ImpedanceComponent c);

/// Simulates models/vsa/awas.yaml for `duration_s`, runs `component` with and without
/// `plan`, and scores the run (errors of K for the stiffness observer, of I and N for the
/// EKF, of all three for the observers). `fault_end_s`: where recovery is measured from.
ImpedanceFaultRun runImpedanceUnderFaults(ImpedanceComponent component, const FaultPlan& plan, double fault_end_s,
                                          double duration_s = 10.0);

std::vector<FaultOutcome> impedanceFaultMatrix(double duration_s = 10.0);

}  // namespace bioaware::faults
