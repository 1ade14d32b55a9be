// Running an observer over a whole log and scoring it against a simulation's truth: the mean
// relative error after a start-up time, the figure of merit of figs. 3.5 and 3.7.
#pragma once

#include <string>
#include <vector>

#include "bioaware/impedance/impedance_observer.hpp"
#include "bioaware/impedance/simulator.hpp"

namespace bioaware::impedance {

/// A models/vsa/*.yaml file: the actuator, its simulated experiment and both observer tunings.
struct VsaExperiment {
  VsaModel model;
  SimulationConfig simulation;
  ImpedanceObserverConfig baseline, improved;
};
VsaExperiment loadVsaExperiment(const std::string& path);

/// Estimates in time order, one per sample once the observer is warm.
struct EstimateSeries {
  std::vector<ImpedanceEstimate> estimates;
  int lag = 0;          ///< samples between a sample and the estimate that describes it
  long rejected = 0;    ///< non-finite samples skipped
};

EstimateSeries runObserver(ObserverKind kind, const ImpedanceObserverConfig& config,
                           const std::vector<ImpedanceSample>& log);

/// Estimates are scored from this time on: the first second is the observers' start-up (the
/// thesis's figs. 3.5 and 3.7 judge the converged estimates; docs/impedance.md).
inline constexpr double kScoreStart_s = 1.0;

struct ImpedanceErrors {
  double stiffness_mre = 0.0, damping_mre = 0.0, inertia_mre = 0.0;
};

/// Mean over estimates with t >= start_s of |estimate - truth| / |truth|, the truth taken at
/// the time the estimate describes; a non-finite estimate counts as relative error 1.
ImpedanceErrors meanRelativeErrors(const EstimateSeries& series, const SimulatedRun& run,
                                   double sample_time_s, double start_s);
/// A run's truth as `bioaware impedance simulate --truth` writes it (CSV t_s,
/// stiffness_Nm_per_rad, damping_Nms_per_rad, inertia_kgm2), time strictly increasing.
struct ImpedanceTruth {
  std::vector<double> t_s, stiffness_Nm_per_rad, damping_Nms_per_rad, inertia_kgm2;
};
/// Throws InputError naming the file, line and column.
ImpedanceTruth readImpedanceTruth(const std::string& path);
ImpedanceTruth parseImpedanceTruth(const std::string& text, const std::string& source);
/// The truth CSV (the truth of a run, or one read), in the columns the reader takes.
void writeImpedanceTruth(const std::string& path, const ImpedanceTruth& truth);
void writeImpedanceTruth(const std::string& path, const SimulatedRun& run);

/// The columns of the estimate CSV, the truth CSV's too (a truth is what the estimates should
/// have been): t_s, stiffness_Nm_per_rad, damping_Nms_per_rad, inertia_kgm2.
const std::vector<std::string>& impedanceEstimateColumns();
/// The estimate CSV of `impedance observe --out`: one row per estimate, t_s the time it
/// describes; an undefined estimate (no positive 1/I yet) an empty cell.
void writeImpedanceEstimates(const std::string& path, const EstimateSeries& series);
/// Reads it back (an empty cell is NaN; `lag` and `rejected` are not in the file: 0).
/// Throws InputError naming the file, line and column.
EstimateSeries readImpedanceEstimates(const std::string& path);
EstimateSeries parseImpedanceEstimates(const std::string& text, const std::string& source);

/// The errors of meanRelativeErrors against a truth file: each estimate with t >= start_s
/// scored against the truth sample nearest its time (estimates beyond the truth's span by
/// more than one truth step are left out); `scored` receives how many were scored.
ImpedanceErrors meanRelativeErrors(const EstimateSeries& series, const ImpedanceTruth& truth, double start_s,
                                   long* scored = nullptr);

/// Same, restricted to estimates with t >= `from_fraction` of the run (convergence test).
ImpedanceErrors tailRelativeErrors(const EstimateSeries& series, const SimulatedRun& run,
                                   double sample_time_s, double from_fraction);

}  // namespace bioaware::impedance
