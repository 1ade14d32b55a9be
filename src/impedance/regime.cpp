// Regimes of the impedance experiments: reading them, applying them to an experiment, and
// running the thesis's observer and ours in one.
#include "bioaware/impedance/regime.hpp"

#include <cmath>
#include <numbers>

#include "bioaware/core/error.hpp"
#include "bioaware/core/yaml.hpp"
#include "model_yaml.hpp"

namespace bioaware::impedance {
namespace {

void scaleSignal(TorqueSignal& s, double offset_scale, double amplitude_scale, double frequency_scale) {
  s.offset_Nm *= offset_scale;
  for (auto& sine : s.sines) {
    sine.amplitude_Nm *= amplitude_scale;
    sine.frequency_Hz *= frequency_scale;
  }
  s.sawtooth_amplitude_Nm *= amplitude_scale;
  s.sawtooth_period_s /= frequency_scale;
}

void scaleMotor(MotorTorque& m, const ImpedanceRegime& r) {
  scaleSignal(m.motion, r.motion_scale, r.motion_scale, r.frequency_scale);
  scaleSignal(m.stiffness, r.stiffness_mean_scale, r.stiffness_variation_scale, r.frequency_scale);
}

double positive(const yaml::Field& f) { return f.asPositive(); }

}  // namespace

const char* toString(EkfDiscreteModel m) { return m == EkfDiscreteModel::Printed ? "printed" : "corrected"; }
const char* toString(AngleUnit u) { return u == AngleUnit::Degree ? "deg" : "rad"; }

EkfDiscreteModel parseDiscreteModel(const std::string& m, const std::string& field) {
  if (m == "printed") return EkfDiscreteModel::Printed;
  if (m == "corrected") return EkfDiscreteModel::Corrected;
  throw InputError(field, "expected 'printed' or 'corrected', got " + showValue(m));
}

AngleUnit parseAngleUnit(const std::string& u, const std::string& field) {
  if (u == "rad") return AngleUnit::Radian;
  if (u == "deg") return AngleUnit::Degree;
  throw InputError(field, "expected 'rad' or 'deg', got " + showValue(u));
}

ImpedanceRegime baseRegime(const VsaExperiment& e, const std::string& name) {
  ImpedanceRegime r;
  r.name = name;
  r.sample_time_s = e.simulation.sample_time_s;
  r.duration_s = e.simulation.duration_s;
  r.encoder_bits = e.simulation.encoder_bits;
  r.torque_noise_fraction = e.simulation.torque_noise_fraction;
  r.tau_ext = e.simulation.tau_ext;
  return r;
}

ImpedanceRegime readRegime(const yaml::Field& f, const ImpedanceRegime& base, const std::string& name) {
  ImpedanceRegime r = base;
  r.name = name;
  if (f.has("sample_time_s")) r.sample_time_s = positive(f["sample_time_s"]);
  if (f.has("duration_s")) r.duration_s = positive(f["duration_s"]);
  if (f.has("motion_scale")) r.motion_scale = f["motion_scale"].asNonNegative();
  if (f.has("stiffness_mean_scale")) r.stiffness_mean_scale = f["stiffness_mean_scale"].asNonNegative();
  if (f.has("stiffness_variation_scale")) r.stiffness_variation_scale = f["stiffness_variation_scale"].asNonNegative();
  if (f.has("frequency_scale")) r.frequency_scale = positive(f["frequency_scale"]);
  if (f.has("encoder_bits")) {
    r.encoder_bits = f["encoder_bits"].asInt();
    if (r.encoder_bits < 4 || r.encoder_bits > 32) {
      throw InputError(f.path + ".encoder_bits", "must be in [4, 32], got " + showValue(r.encoder_bits));
    }
  }
  if (f.has("torque_noise_fraction")) r.torque_noise_fraction = f["torque_noise_fraction"].asNonNegative();
  if (f.has("discrete_model")) r.discrete_model = parseDiscreteModel(f["discrete_model"].asString(), f.path + ".discrete_model");
  if (f.has("angle_unit")) r.angle_unit = parseAngleUnit(f["angle_unit"].asString(), f.path + ".angle_unit");
  if (f.has("tau_ext")) r.tau_ext = readTorqueSignal(f["tau_ext"]);
  return r;
}

ImpedanceRegime regimeFromFile(const std::string& path, const std::string& name) {
  const auto root = yaml::loadFile(path);
  const ImpedanceRegime base = baseRegime(loadVsaExperiment(path), name);
  if (!root.has("regimes") || !root["regimes"].has(name)) {
    throw InputError(root.path + ".regimes", "no regime " + showValue(name));
  }
  return readRegime(root["regimes"][name], base, name);
}

SimulationConfig simulationIn(const VsaExperiment& e, const ImpedanceRegime& r) {
  SimulationConfig c = e.simulation;
  c.sample_time_s = r.sample_time_s;
  c.duration_s = r.duration_s;
  c.encoder_bits = r.encoder_bits;
  c.torque_noise_fraction = r.torque_noise_fraction;
  c.tau_ext = r.tau_ext;
  // The integration step: the file's, or shorter so that it divides the sample time.
  const long substeps = std::max(1L, static_cast<long>(std::ceil(r.sample_time_s / e.simulation.internal_step_s - 1e-9)));
  c.internal_step_s = r.sample_time_s / static_cast<double>(substeps);
  scaleMotor(c.tau1, r);
  scaleMotor(c.tau2, r);
  return c;
}

EstimateSeries runObserverIn(ObserverKind kind, const ImpedanceObserverConfig& config,
                             const std::vector<ImpedanceSample>& log, AngleUnit unit) {
  if (unit == AngleUnit::Radian) return runObserver(kind, config, log);
  const double deg = 180.0 / std::numbers::pi;
  std::vector<ImpedanceSample> in_degrees = log;
  for (auto& s : in_degrees) {
    s.q_rad *= deg;
    s.theta1_rad *= deg;
    s.theta2_rad *= deg;
  }
  EstimateSeries series = runObserver(kind, config, in_degrees);
  // K [N m/deg], N [N m s/deg], I [kg m^2 (rad/deg)]: each times deg/rad back to SI.
  for (auto& x : series.estimates) {
    x.stiffness_Nm_per_rad *= deg;
    x.damping_Nms_per_rad *= deg;
    x.inertia_kgm2 *= deg;
  }
  return series;
}

RegimeRun runInRegime(const VsaExperiment& e, const ImpedanceRegime& r, const RegimeRunOptions& o) {
  const SimulationConfig sim = simulationIn(e, r);
  RegimeRun out;
  out.run = simulate(e.model, sim);
  ImpedanceObserverConfig baseline = e.baseline, improved = e.improved;
  baseline.sample_time_s = improved.sample_time_s = r.sample_time_s;
  baseline.ekf.model = r.discrete_model;
  const double T = r.sample_time_s;
  const auto& log = out.run.log;
  const auto score = [&](EstimateSeries&& s, EstimateSeries& keep, ImpedanceErrors& errors) {
    errors = meanRelativeErrors(s, out.run, T, kScoreFrom_s);
    if (o.keep_series) keep = std::move(s);
  };
  score(runObserverIn(ObserverKind::Decoupled, baseline, log, r.angle_unit), out.baseline, out.baseline_errors);
  score(runObserver(ObserverKind::Decoupled, improved, log), out.improved, out.improved_errors);
  if (o.combined) {
    score(runObserverIn(ObserverKind::Combined, baseline, log, r.angle_unit), out.baseline_combined,
          out.baseline_combined_errors);
    if (o.improved_combined) {
      score(runObserver(ObserverKind::Combined, improved, log), out.improved_combined, out.improved_combined_errors);
    }
  }
  if (!o.keep_series) out.run.log.clear();
  return out;
}

}  // namespace bioaware::impedance
