// When does the combined observer (3.22)-(3.24) converge? Sec. 3.4.2 says: when the initial
// errors on I and N (and the influence of Sigma_u) are small. A grid over the start, an
// external torque on the link and the angle unit, run in a regime, answers it.
#pragma once

#include <string>
#include <vector>

#include "bioaware/impedance/regime.hpp"

namespace bioaware::impedance {

/// `config` started at (1 + relative_error) times the truth of `model`: K(0) = the link
/// stiffness at rest, 1/I and N/I of the EKF's x0 from I and N so scaled (the measured states
/// start at the first sample anyway). Q, R, P0 and alpha are kept: only the start moves.
ImpedanceObserverConfig startedNearTruth(const ImpedanceObserverConfig& config, const VsaModel& model,
                                         double relative_error);

/// One cell: how the observers start, the external torque on the link, the angle unit.
struct CombinedStart {
  bool as_printed = true;       ///< x0 = 0 and K(0) = 0 as sec. 3.5.1 prints; else near the truth
  double relative_error = 0.0;  ///< when !as_printed: every initial estimate is (1 + e) x truth
  double tau_ext_amplitude_Nm = 0.0;  ///< a sine on the link at tau_ext_frequency_Hz (0: none)
  double tau_ext_frequency_Hz = 0.7;
  AngleUnit angle_unit = AngleUnit::Radian;
};

struct CombinedCell {
  CombinedStart start;
  ImpedanceErrors baseline, improved;            ///< mean relative errors after kScoreFrom_s
  ImpedanceErrors baseline_tail, improved_tail;  ///< over the second half of the run
  bool baseline_converged = false, improved_converged = false;
};

/// Converged: every tail error below 0.1 and, started near the truth, below 3/4 of the initial
/// error e (the estimates moved a quarter of the way to the truth at least: without a link
/// torque they stay at e, docs/impedance.md).
bool combinedConverged(const ImpedanceErrors& tail, const CombinedStart& start);

/// The combined observers, the thesis's tuning and ours, in `regime` with each start; the
/// regime's own tau_ext is replaced by the start's.
CombinedCell runCombined(const VsaExperiment& experiment, const ImpedanceRegime& regime, const CombinedStart& start);

/// The grid of a models/vsa/*.yaml file's `combined_conditions` map: every combination of
/// `start` (a list of "printed" or relative errors), `tau_ext_amplitude_Nm` and `angle_unit`,
/// at `tau_ext_frequency_Hz`. InputError naming the key on a bad entry. The text form of the
/// map, parseCombinedGrid, is in impedance/model_text.hpp.
std::vector<CombinedStart> loadCombinedGrid(const std::string& path);

}  // namespace bioaware::impedance
