// The simulated regime an impedance experiment runs in: what the thesis leaves open (sample
// time, input amplitudes and frequencies, sensors, the discrete form and angle unit of its
// observers), applied to a models/vsa/*.yaml experiment, and one run of both observers in it.
#pragma once

#include <string>
#include <vector>

#include "bioaware/impedance/evaluation.hpp"

namespace bioaware::impedance {

/// The unit the thesis's observer sees angles in (its gains and covariances carry none).
enum class AngleUnit { Radian, Degree };

/// A regime: the experiment's `experiment` map with these settings in place of its own.
/// The scales multiply the parts of the motor torques (MotorTorque): `motion_scale` every
/// amplitude and offset of the motion parts, `stiffness_mean_scale` the offsets of the
/// stiffness parts (the AA co-contraction's mean, the AwAS ball-screw balance),
/// `stiffness_variation_scale` their sines and sawtooth, `frequency_scale` every frequency
/// (a sawtooth's period is divided by it).
struct ImpedanceRegime {
  std::string name;
  double sample_time_s = 1e-3;  ///< T_c of (3.27)-(3.30), also the sensors' sampling
  double duration_s = 10.0;
  double motion_scale = 1.0;
  double stiffness_mean_scale = 1.0;
  double stiffness_variation_scale = 1.0;
  double frequency_scale = 1.0;
  int encoder_bits = 14;              ///< every angle quantized to 2 pi / 2^bits
  double torque_noise_fraction = 0.002;  ///< sigma of the torque sensors, fraction of full scale
  /// How the thesis's (baseline) observer is read; ours always uses its own corrected forms.
  EkfDiscreteModel discrete_model = EkfDiscreteModel::Corrected;
  AngleUnit angle_unit = AngleUnit::Radian;
  /// External torque on the link (the thesis feeds only the motors: none). Used by the
  /// combined observer's convergence study: it makes the common scale of (K, I, N) observable.
  TorqueSignal tau_ext;
};

/// The regime an experiment file's `experiment` map describes (all scales 1, corrected, rad).
ImpedanceRegime baseRegime(const VsaExperiment& experiment, const std::string& name);
/// The regime `name` of the file's `regimes` map, over its base regime. InputError if absent.
/// A regime map gives the keys of ImpedanceRegime it changes, plus `discrete_model:
/// printed|corrected`, `angle_unit: rad|deg`, `tau_ext: <signal>`; InputError names the key on
/// a bad value. The text form of one regime map, parseRegime, is in impedance/model_text.hpp.
ImpedanceRegime regimeFromFile(const std::string& path, const std::string& name);

/// The experiment's simulation in the regime (signals scaled, sensors and sampling replaced).
/// Throws InputError if the sample time is not a multiple of a <= 1e-4 s integration step.
SimulationConfig simulationIn(const VsaExperiment& experiment, const ImpedanceRegime& regime);

/// Runs the observer as the regime reads it: with AngleUnit::Degree every angle of the log is
/// given to it in degrees and its estimates are converted back to SI (N m/rad, N m s/rad, kg m^2).
EstimateSeries runObserverIn(ObserverKind kind, const ImpedanceObserverConfig& config,
                             const std::vector<ImpedanceSample>& log, AngleUnit unit);

/// The estimates' mean relative errors are taken over t >= this (docs/impedance.md).
constexpr double kScoreFrom_s = 1.0;

/// One simulated run in a regime and every observer on it.
struct RegimeRun {
  SimulatedRun run;
  EstimateSeries baseline, improved;                     ///< decoupled observers
  EstimateSeries baseline_combined, improved_combined;   ///< empty unless asked for
  ImpedanceErrors baseline_errors, improved_errors;
  ImpedanceErrors baseline_combined_errors, improved_combined_errors;
};

struct RegimeRunOptions {
  bool combined = true;           ///< also run the thesis's combined observer
  bool improved_combined = true;  ///< and ours (when `combined`)
  bool keep_series = true;  ///< keep the log and the estimates (false: only the errors)
};

/// Simulates the experiment in the regime and runs the thesis's observer (`baseline`, read as
/// the regime says) and ours (`improved`) on the same log.
RegimeRun runInRegime(const VsaExperiment& experiment, const ImpedanceRegime& regime,
                      const RegimeRunOptions& options = {});

const char* toString(EkfDiscreteModel model);
const char* toString(AngleUnit unit);
/// "printed" / "corrected" and "rad" / "deg"; InputError(field, ...) otherwise.
EkfDiscreteModel parseDiscreteModel(const std::string& text, const std::string& field);
AngleUnit parseAngleUnit(const std::string& text, const std::string& field);

}  // namespace bioaware::impedance
