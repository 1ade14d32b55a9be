// RK4 integration of (3.10) with sampled, quantized and noisy sensors.
#include "bioaware/impedance/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "bioaware/core/error.hpp"
#include "bioaware/core/yaml.hpp"
#include "model_yaml.hpp"
#include "bioaware/core/stop.hpp"

namespace bioaware::impedance {

double TorqueSignal::at(double t) const {
  double v = offset_Nm;
  for (const auto& s : sines) v += s.amplitude_Nm * std::sin(2.0 * std::numbers::pi * s.frequency_Hz * t + s.phase_rad);
  if (sawtooth_amplitude_Nm != 0.0) {
    const double phase = t / sawtooth_period_s;
    v += sawtooth_amplitude_Nm * (phase - std::floor(phase));
  }
  return v;
}

namespace {
std::string bytesText(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 6) bytes /= 1024.0, ++u;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
  return buf;
}
}  // namespace

void checkSimulationSize(const SimulationConfig& c, const std::string& field) {
  if (!(c.sample_time_s > 0.0)) return;  // refused by simulate() with its own field
  const double per_sample = sizeof(ImpedanceSample) + sizeof(double);
  const double samples = std::floor(c.duration_s / c.sample_time_s + 1e-9) + 1.0;
  const double bytes = samples * per_sample;
  if (!(bytes <= kMaxSimulationBytes)) {
    const double max_s = (std::floor(kMaxSimulationBytes / per_sample) - 1.0) * c.sample_time_s;
    char n[32], d[32];
    std::snprintf(n, sizeof n, "%.4g", samples);
    std::snprintf(d, sizeof d, "%.6g", max_s);
    throw InputError(field, showValue(c.duration_s) + " s at a sample time of " + showValue(c.sample_time_s) + " s is " + n +
                                " samples, " + bytesText(bytes) + " of memory; at most " + bytesText(kMaxSimulationBytes) +
                                " is simulated at once (" + d + " s)");
  }
}

SimulatedRun simulate(const VsaModel& m, const SimulationConfig& c, const std::function<void(double)>& progress) {
  if (!(c.internal_step_s > 0.0 && c.internal_step_s <= 1e-4 + 1e-15)) {
    throw InputError("internal_step_s", "must be in (0, 1e-4] s, got " + showValue(c.internal_step_s));
  }
  const double ratio = c.sample_time_s / c.internal_step_s;
  const long substeps = std::lround(ratio);
  if (substeps < 1 || std::abs(ratio - substeps) > 1e-9 * ratio) {
    throw InputError("sample_time_s", "must be a multiple of internal_step_s, got " + showValue(c.sample_time_s));
  }
  if (!(c.duration_s > c.sample_time_s)) throw InputError("duration_s", "must exceed the sample time, got " + showValue(c.duration_s));
  checkSimulationSize(c, "duration_s");
  if (c.encoder_bits < 4 || c.encoder_bits > 32) throw InputError("encoder_bits", "must be in [4, 32], got " + showValue(c.encoder_bits));
  if (!(c.torque_noise_fraction >= 0.0)) throw InputError("torque_noise_fraction", "must be >= 0, got " + showValue(c.torque_noise_fraction));

  std::mt19937_64 rng(c.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double resolution = 2.0 * std::numbers::pi / std::ldexp(1.0, c.encoder_bits);
  const auto encoder = [&](double angle) { return std::round(angle / resolution) * resolution; };
  const double sigma_torque = c.torque_noise_fraction * m.torque_full_scale_Nm;

  SimulatedRun run;
  run.inertia_true_kgm2 = m.I_kg_m2;
  run.damping_true_Nms_per_rad = m.N_N_m_s_per_rad;
  const long samples = static_cast<long>(std::floor(c.duration_s / c.sample_time_s + 1e-9)) + 1;
  run.log.reserve(samples);
  run.stiffness_true_Nm_per_rad.reserve(samples);

  VsaState x = VsaState::Zero();
  const double h = c.internal_step_s;
  const auto f = [&](double t, const VsaState& s) {
    return vsaDynamics(m, s, c.tau1.at(t), c.tau2.at(t), c.tau_ext.at(t));
  };
  const long report_every = std::max(1L, samples / 100);
  for (long k = 0; k < samples; ++k) {
    if (stopRequested()) {
      run.stopped = true;
      break;
    }
    if (progress && k % report_every == 0) progress(double(k) / double(samples));
    const double t = k * c.sample_time_s;
    if (!x.allFinite()) throw InputError(m.name, "simulation diverged at t = " + showValue(t) + " s");
    ImpedanceSample s;
    s.t_s = t;
    s.q_rad = encoder(x[0]);
    s.theta1_rad = encoder(x[2]);
    s.theta2_rad = encoder(x[4]);
    s.tau1_Nm = c.tau1.at(t);  // commanded motor torques: known exactly
    s.tau2_Nm = c.tau2.at(t);
    s.tau_spring_Nm = elasticTorque(m, x[0], x[2], x[4]) + sigma_torque * gauss(rng);
    s.tau_ext_Nm = c.tau_ext.at(t) + sigma_torque * gauss(rng);
    run.log.push_back(s);
    run.stiffness_true_Nm_per_rad.push_back(linkStiffness(m, x[0], x[2], x[4]));
    for (long j = 0; j < substeps; ++j) {  // classical RK4
      const double tj = t + j * h;
      const VsaState k1 = f(tj, x);
      const VsaState k2 = f(tj + 0.5 * h, x + 0.5 * h * k1);
      const VsaState k3 = f(tj + 0.5 * h, x + 0.5 * h * k2);
      const VsaState k4 = f(tj + h, x + h * k3);
      x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  return run;
}

TorqueSignal readTorqueSignal(const yaml::Field& f) {
  TorqueSignal s;
  if (f.has("offset_Nm")) s.offset_Nm = f["offset_Nm"].asDouble();
  if (f.has("sines")) {
    const auto list = f["sines"];
    for (std::size_t i = 0; i < list.size(); ++i) {
      s.sines.push_back({list[i]["amplitude_Nm"].asDouble(), list[i]["frequency_Hz"].asPositive(),
                         list[i].has("phase_rad") ? list[i]["phase_rad"].asDouble() : 0.0});
    }
  }
  if (f.has("sawtooth")) {
    s.sawtooth_amplitude_Nm = f["sawtooth"]["amplitude_Nm"].asDouble();
    s.sawtooth_period_s = f["sawtooth"]["period_s"].asPositive();
  }
  return s;
}

namespace {

MotorTorque readMotorTorque(const yaml::Field& f) {
  MotorTorque m;
  if (!f.has("motion") && !f.has("stiffness")) {
    m.motion = readTorqueSignal(f);
    return m;
  }
  if (f.has("motion")) m.motion = readTorqueSignal(f["motion"]);
  if (f.has("stiffness")) m.stiffness = readTorqueSignal(f["stiffness"]);
  return m;
}

}  // namespace

SimulationConfig readSimulationConfig(const yaml::Field& f) {
  SimulationConfig c;
  c.duration_s = f["duration_s"].asPositive();
  c.internal_step_s = f["internal_step_s"].asPositive();
  c.sample_time_s = f["sample_time_s"].asPositive();
  c.encoder_bits = f["encoder_bits"].asInt();
  c.torque_noise_fraction = f["torque_noise_fraction"].asNonNegative();
  c.seed = static_cast<std::uint64_t>(f["seed"].asInt());
  c.tau1 = readMotorTorque(f["tau1"]);
  c.tau2 = readMotorTorque(f["tau2"]);
  if (f.has("tau_ext")) c.tau_ext = readTorqueSignal(f["tau_ext"]);
  return c;
}

}  // namespace bioaware::impedance
