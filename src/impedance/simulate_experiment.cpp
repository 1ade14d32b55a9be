// `impedance simulate`: the request's overrides checked, the run, the faulty sensors, the summary.
#include "bioaware/impedance/simulate_experiment.hpp"

#include <algorithm>
#include <cmath>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/impedance/faulty_sensors.hpp"

namespace bioaware::impedance {

SimulateResult simulateExperiment(const SimulateRequest& request, const std::function<void(double)>& progress) {
  const VsaExperiment& e = request.experiment;
  SimulationConfig config = e.simulation;
  if (request.duration_s) {
    const double d = *request.duration_s;
    if (!(d > 0.0) || !std::isfinite(d)) throw InputError("duration_s", "must be > 0 s and finite, got " + showValue(d));
    config.duration_s = d;
  }
  if (request.seed) {
    if (*request.seed < 0) throw InputError("seed", "must be >= 0, got " + std::to_string(*request.seed));
    config.seed = static_cast<std::uint64_t>(*request.seed);
  }
  // Refused before a byte is allocated, naming what set the duration.
  checkSimulationSize(config, request.duration_s ? "duration_s" : request.experiment_name + ": experiment.duration_s");
  std::optional<FaultySensors> sensors;
  if (request.faults) sensors.emplace(*request.faults, config.sample_time_s);  // a bad plan before the run

  SimulateResult r;
  r.run = simulate(e.model, config, progress);
  r.samples = r.run.log.size();
  r.model = e.model.name;
  if (!r.run.stiffness_true_Nm_per_rad.empty()) {
    const auto [lo, hi] = std::minmax_element(r.run.stiffness_true_Nm_per_rad.begin(), r.run.stiffness_true_Nm_per_rad.end());
    r.stiffness_range_Nm_per_rad = {*lo, *hi};
  }
  r.damping_Nms_per_rad = e.model.N_N_m_s_per_rad;
  r.inertia_kgm2 = e.model.I_kg_m2;
  r.motor_inertia_kgm2 = e.model.B1_kg_m2;
  r.motor_damping_Nms_per_rad = e.model.D1_N_m_s_per_rad;
  if (request.faults) {
    // The sensors behind the plan (docs/faults.md); the truth stays the true one.
    r.delivered = applyFaults(r.run.log, *request.faults, config.sample_time_s).samples;
    r.faults = FaultSummary{request.faults_name, r.delivered.size(), r.run.log.size() - r.delivered.size()};
  }
  r.signal = r.run.stopped ? stopSignal() : 0;
  return r;
}

}  // namespace bioaware::impedance
