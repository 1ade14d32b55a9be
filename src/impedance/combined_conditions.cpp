// The combined observer's convergence conditions: starts near the truth, link excitation.
#include "bioaware/impedance/combined_conditions.hpp"

#include <algorithm>

#include "bioaware/core/error.hpp"
#include "bioaware/core/yaml.hpp"
#include "model_yaml.hpp"

namespace bioaware::impedance {

ImpedanceObserverConfig startedNearTruth(const ImpedanceObserverConfig& config, const VsaModel& m, double e) {
  ImpedanceObserverConfig c = config;
  const double I0 = m.I_kg_m2 * (1.0 + e), N0 = m.N_N_m_s_per_rad * (1.0 + e);
  c.ekf.x0[2] = 1.0 / I0;  // (3.26): x3 = 1/I, x4 = N/I
  c.ekf.x0[3] = N0 / I0;
  c.stiffness.initial_Nm_per_rad = (1.0 + e) * linkStiffness(m, 0.0, 0.0, 0.0);  // the run starts at rest
  return c;
}

bool combinedConverged(const ImpedanceErrors& t, const CombinedStart& s) {
  const double bound = s.as_printed ? 0.1 : std::min(0.1, 0.75 * std::abs(s.relative_error));
  return t.stiffness_mre < bound && t.damping_mre < bound && t.inertia_mre < bound;
}

CombinedCell runCombined(const VsaExperiment& e, const ImpedanceRegime& regime, const CombinedStart& s) {
  ImpedanceRegime r = regime;
  r.tau_ext = TorqueSignal{};
  if (s.tau_ext_amplitude_Nm != 0.0) r.tau_ext.sines = {{s.tau_ext_amplitude_Nm, s.tau_ext_frequency_Hz, 0.0}};
  const SimulatedRun run = simulate(e.model, simulationIn(e, r));
  ImpedanceObserverConfig baseline = e.baseline, improved = e.improved;
  if (!s.as_printed) {
    baseline = startedNearTruth(baseline, e.model, s.relative_error);
    improved = startedNearTruth(improved, e.model, s.relative_error);
  }
  baseline.sample_time_s = improved.sample_time_s = r.sample_time_s;
  baseline.ekf.model = r.discrete_model;
  const double T = r.sample_time_s;
  CombinedCell c;
  c.start = s;
  const EstimateSeries b = runObserverIn(ObserverKind::Combined, baseline, run.log, s.angle_unit);
  const EstimateSeries i = runObserver(ObserverKind::Combined, improved, run.log);
  c.baseline = meanRelativeErrors(b, run, T, kScoreFrom_s);
  c.improved = meanRelativeErrors(i, run, T, kScoreFrom_s);
  c.baseline_tail = tailRelativeErrors(b, run, T, 0.5);
  c.improved_tail = tailRelativeErrors(i, run, T, 0.5);
  c.baseline_converged = combinedConverged(c.baseline_tail, s);
  c.improved_converged = combinedConverged(c.improved_tail, s);
  return c;
}

std::vector<CombinedStart> readCombinedGrid(const yaml::Field& f) {
  struct Start {
    bool printed;
    double error;
  };
  std::vector<Start> starts;
  const auto list = f["start"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].node.IsScalar() && list[i].node.as<std::string>() == "printed") {
      starts.push_back({true, 0.0});
    } else {
      starts.push_back({false, list[i].asDouble()});
    }
  }
  const Eigen::VectorXd amplitudes = f["tau_ext_amplitude_Nm"].asVector();
  const double frequency = f["tau_ext_frequency_Hz"].asPositive();
  std::vector<AngleUnit> units;
  const auto u = f["angle_unit"];
  for (std::size_t i = 0; i < u.size(); ++i) units.push_back(parseAngleUnit(u[i].asString(), u[i].path));
  if (starts.empty() || amplitudes.size() == 0 || units.empty()) {
    throw InputError(f.path, "start, tau_ext_amplitude_Nm and angle_unit each need at least one value");
  }
  std::vector<CombinedStart> grid;
  for (AngleUnit unit : units) {
    for (double a : amplitudes) {
      for (const Start& s : starts) grid.push_back({s.printed, s.error, a, frequency, unit});
    }
  }
  return grid;
}

}  // namespace bioaware::impedance
