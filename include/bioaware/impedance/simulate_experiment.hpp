// `impedance simulate` as one typed call: a models/vsa/*.yaml experiment (its duration and seed
// optionally replaced, its sensors optionally behind a fault plan) simulated into a log and its truth.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bioaware/core/fault_plan.hpp"
#include "bioaware/impedance/evaluation.hpp"

namespace bioaware::impedance {

struct SimulateRequest {
  VsaExperiment experiment;
  std::string experiment_name = "experiment";  ///< names the model file in messages (its path)
  std::optional<double> duration_s;            ///< in place of the file's experiment.duration_s
  std::optional<std::int64_t> seed;            ///< in place of the file's experiment.seed (>= 0)
  std::optional<FaultPlan> faults;             ///< the sensors behind this plan (docs/faults.md)
  std::string faults_name = "faults";          ///< names the plan in the result (its path)
};

/// What a fault plan did to the log.
struct FaultSummary {
  std::string plan;           ///< the plan's name (its path)
  std::size_t delivered = 0;  ///< samples the faulty sensors delivered
  std::size_t dropped = 0;    ///< samples they dropped
};

/// What `impedance simulate --json` prints (the JSON keys are these fields' names, the run and
/// the delivered log aside).
struct SimulateResult {
  std::size_t samples = 0;  ///< samples simulated (the true log's)
  std::string model;        ///< the model's name
  std::array<double, 2> stiffness_range_Nm_per_rad{0.0, 0.0};  ///< of the true link stiffness
  double damping_Nms_per_rad = 0.0;        ///< the link's N
  double inertia_kgm2 = 0.0;               ///< the link's I
  double motor_inertia_kgm2 = 0.0;         ///< B1, what `observe --motor-inertia` takes
  double motor_damping_Nms_per_rad = 0.0;  ///< D1, what `observe --motor-damping` takes
  std::optional<FaultSummary> faults;      ///< with a fault plan
  int signal = 0;                          ///< the stop signal that ended the run early, 0: none
  SimulatedRun run;                        ///< the true log and truth (the truth CSV: writeImpedanceTruth)
  std::vector<ImpedanceSample> delivered;  ///< with a fault plan, what the sensors delivered (empty without)
  /// The log the sensors delivered: `delivered` behind a plan, else the true one.
  const std::vector<ImpedanceSample>& sensorLog() const { return faults ? delivered : run.log; }
};

/// Simulates the experiment (simulator.hpp's simulate: stopped early by a stop request,
/// `progress` called with the fraction done). Throws InputError naming the field
/// ("duration_s", "seed", or the model file's experiment.duration_s) for a duration not > 0
/// and finite, a negative seed, a run beyond kMaxSimulationBytes, a plan naming a channel the
/// log does not have.
SimulateResult simulateExperiment(const SimulateRequest& request, const std::function<void(double)>& progress = {});

}  // namespace bioaware::impedance
