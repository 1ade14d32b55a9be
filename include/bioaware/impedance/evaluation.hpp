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

struct ImpedanceErrors {
  double stiffness_mre = 0.0, damping_mre = 0.0, inertia_mre = 0.0;
};

/// Mean over estimates with t >= start_s of |estimate - truth| / |truth|, the truth taken at
/// the time the estimate describes; a non-finite estimate counts as relative error 1.
ImpedanceErrors meanRelativeErrors(const EstimateSeries& series, const SimulatedRun& run,
                                   double sample_time_s, double start_s);
/// Same, restricted to estimates with t >= `from_fraction` of the run (convergence test).
ImpedanceErrors tailRelativeErrors(const EstimateSeries& series, const SimulatedRun& run,
                                   double sample_time_s, double from_fraction);

}  // namespace bioaware::impedance
