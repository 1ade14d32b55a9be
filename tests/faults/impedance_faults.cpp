// Impedance observers under injected sensor faults, scored against the fault-free run.
#include "impedance_faults.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "bioaware/impedance/faulty_sensors.hpp"
#include "bioaware/core/model_path.hpp"

namespace bioaware::faults {

using namespace impedance;

const char* toString(ImpedanceComponent c) {
  switch (c) {
    case ImpedanceComponent::StiffnessObserver: return "stiffness observer (3.28)";
    case ImpedanceComponent::LinkEkf: return "link EKF (3.25)-(3.27)";
    case ImpedanceComponent::Decoupled: return "decoupled observer";
    case ImpedanceComponent::Combined: return "combined observer";
  }
  return "unknown";
}

double impedanceRecoveryBound_s(ImpedanceComponent c) {
  switch (c) {
    case ImpedanceComponent::Decoupled: return 4.0;
    default: return 2.0;
  }
}

Fault impedanceFault(FaultKind kind, double start_s, double duration_s) {
  Fault f;
  f.kind = kind;
  f.start_s = start_s;
  f.duration_s = duration_s;
  switch (kind) {
    case FaultKind::Drop: f.probability = 0.5; break;
    case FaultKind::Freeze: f.channel = "q_rad"; break;
    case FaultKind::Spike: f.channel = "q_rad", f.magnitude = 0.1, f.probability = 0.02; break;
    case FaultKind::NaN: break;
    case FaultKind::Delay: f.channel = "q_rad", f.magnitude = 0.02; break;
    case FaultKind::Disconnect: break;
    case FaultKind::ClockJump: f.magnitude = -0.25, f.duration_s = std::numeric_limits<double>::infinity(); break;
  }
  return f;
}

namespace {

const VsaExperiment& awas() {
  static const VsaExperiment e = loadVsaExperiment(findModel("vsa/awas.yaml").string());
  return e;
}

const SimulatedRun& simulated(double duration_s) {
  static std::map<double, SimulatedRun> cache;
  auto it = cache.find(duration_s);
  if (it == cache.end()) {
    auto config = awas().simulation;
    config.duration_s = duration_s;
    // An external torque on the link: the combined observer needs it to see I and N
    // (sec. 3.4.2); the others measure it and are indifferent.
    config.tau_ext.sines = {{1.5, 0.7, 0.0}};
    it = cache.emplace(duration_s, simulate(awas().model, config)).first;
  }
  return it->second;
}

/// One estimate: the true sample it describes and its values (NaN when not scored).
struct Estimate {
  long index;
  double K, I, N;
};

/// Runs `component` over delivered samples; `true_index[j]` is the true sample of delivered j.
struct ComponentRun {
  std::vector<Estimate> estimates;
  long rejected = 0, resyncs = 0;
};

ComponentRun runComponent(ImpedanceComponent c, const std::vector<ImpedanceSample>& samples,
                          const std::vector<long>& true_index) {
  const auto& e = awas();
  const double T = e.simulation.sample_time_s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ComponentRun out;
  out.estimates.reserve(samples.size());
  switch (c) {
    case ImpedanceComponent::StiffnessObserver: {
      // The gradient law (3.28) with the thesis's gain on Savitzky-Golay rates (on the
      // backward differences (3.30) of 14-bit encoders it diverges without any fault).
      auto sc = e.baseline.stiffness;
      sc.alpha = 300.0;  // discrete (3.28) is stable for T alpha |q' - th1'| < 2: the thesis's 2000 is not here
      StiffnessObserver obs(sc);
      DerivativeFilter fq(e.improved.derivative, T), f1(e.improved.derivative, T), f2(e.improved.derivative, T),
          fs(e.improved.derivative, T);
      for (std::size_t j = 0; j < samples.size(); ++j) {
        const auto& s = samples[j];
        fq.push(s.q_rad), f1.push(s.theta1_rad), f2.push(s.theta2_rad), fs.push(s.tau_spring_Nm);
        if (!fq.ready()) continue;
        const JointKinematics k{fq.value(0), fq.value(1), f1.value(0), f1.value(1), f2.value(0), f2.value(1)};
        if (!obs.step(fs.value(1), k, T)) ++out.rejected;
        const long d = static_cast<long>(j) - fq.lag();
        out.estimates.push_back({true_index[std::size_t(std::max(0L, d))], obs.stiffness(), nan, nan});
      }
      break;
    }
    case ImpedanceComponent::LinkEkf: {
      // The EKF alone on u = tau_ext - Sigma and Savitzky-Golay q, q' (the improved tuning).
      LinkEkf ekf(e.improved.ekf, T);
      DerivativeFilter fq(e.improved.derivative, T), fs(e.improved.derivative, T), fe(e.improved.derivative, T);
      bool started = false;
      for (std::size_t j = 0; j < samples.size(); ++j) {
        const auto& s = samples[j];
        fq.push(s.q_rad), fs.push(s.tau_spring_Nm), fe.push(s.tau_ext_Nm);
        if (!fq.ready()) continue;
        if (!started) ekf.setKinematics(fq.value(0), fq.value(1)), started = true;
        if (ekf.step(fe.value(0) - fs.value(0), fq.value(0), fq.value(1)) == EkfStatus::NonFiniteInput) ++out.rejected;
        const long d = static_cast<long>(j) - fq.lag();
        out.estimates.push_back({true_index[std::size_t(std::max(0L, d))], nan, ekf.inertia(), ekf.damping()});
      }
      break;
    }
    case ImpedanceComponent::Decoupled:
    case ImpedanceComponent::Combined: {
      auto config = e.improved;
      if (c == ImpedanceComponent::Combined) {
        // As sec. 3.4.2 asks (and tests/impedance/test_impedance_observer.cpp): started near
        // the truth, with the third derivative of q from a degree-5 fit.
        const SimulatedRun& run = simulated(10.0);
        config.derivative = {DerivativeKind::SavitzkyGolay, 15, 5};
        config.ekf.x0 = Eigen::Vector4d(0.0, 0.0, 1.0 / run.inertia_true_kgm2,
                                        run.damping_true_Nms_per_rad / run.inertia_true_kgm2);
        config.ekf.P0 = Eigen::Vector4d(1e-6, 1e-6, 1e-2, 1e-2).asDiagonal();
        config.stiffness.initial_Nm_per_rad = run.stiffness_true_Nm_per_rad.front();
      }
      ImpedanceObserver obs(c == ImpedanceComponent::Decoupled ? ObserverKind::Decoupled : ObserverKind::Combined,
                            config);
      for (std::size_t j = 0; j < samples.size(); ++j) {
        if (obs.step(samples[j]) != StepStatus::Ok) continue;
        const auto est = obs.estimate();
        const long d = static_cast<long>(j) - obs.lag();
        out.estimates.push_back({true_index[std::size_t(std::max(0L, d))], est.stiffness_Nm_per_rad,
                                 est.inertia_kgm2, est.damping_Nms_per_rad});
      }
      out.rejected = obs.rejectedSamples();
      out.resyncs = obs.timeResyncs();
      break;
    }
  }
  return out;
}

double worstError(const Estimate& est, const SimulatedRun& run, ImpedanceComponent c) {
  const auto rel = [](double v, double truth) {
    return std::isfinite(v) ? std::abs(v - truth) / std::abs(truth) : std::numeric_limits<double>::infinity();
  };
  double e = 0.0;
  if (c != ImpedanceComponent::LinkEkf) e = std::max(e, rel(est.K, run.stiffness_true_Nm_per_rad[std::size_t(est.index)]));
  if (c != ImpedanceComponent::StiffnessObserver) {
    e = std::max(e, rel(est.I, run.inertia_true_kgm2));
    e = std::max(e, rel(est.N, run.damping_true_Nms_per_rad));
  }
  return e;
}

}  // namespace

ImpedanceFaultRun runImpedanceUnderFaults(ImpedanceComponent c, const FaultPlan& plan, double fault_end_s,
                                          double duration_s) {
  const SimulatedRun& run = simulated(duration_s);
  const double T = awas().simulation.sample_time_s;
  std::vector<long> all(run.log.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<long>(k);
  const auto ref = runComponent(c, run.log, all);
  const auto faulty = applyFaults(run.log, plan, T);
  const auto hit = runComponent(c, faulty.samples, faulty.true_index);

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> ref_error(run.log.size(), inf);
  for (const auto& est : ref.estimates) ref_error[std::size_t(est.index)] = worstError(est, run, c);
  // The fault-free estimate is finite from here on (the EKF's 1/I may start negative).
  long finite_from = static_cast<long>(run.log.size());
  for (auto it = ref.estimates.rbegin(); it != ref.estimates.rend() && std::isfinite(ref_error[std::size_t(it->index)]); ++it) {
    finite_from = it->index;
  }

  ImpedanceFaultRun out;
  out.rejected = hit.rejected;
  out.resyncs = hit.resyncs;
  double ref_worst = 0.0;
  for (const auto& est : ref.estimates) {
    if (est.index * T >= fault_end_s) ref_worst = std::max(ref_worst, ref_error[std::size_t(est.index)]);
  }
  out.band = 1.5 * ref_worst + 0.01;
  double last_out = -inf;
  for (const auto& est : hit.estimates) {
    const double err = worstError(est, run, c);
    const double t = est.index * T;
    out.t_s.push_back(t);
    out.error.push_back(err);
    out.error_ref.push_back(ref_error[std::size_t(est.index)]);
    if (est.index >= finite_from && !std::isfinite(err)) out.finite = false;
    if (t >= fault_end_s && !(err <= out.band)) last_out = t;
  }
  // Never back in the band, or no estimate after the fault at all: the whole remaining run.
  const bool any_after = !out.t_s.empty() && out.t_s.back() >= fault_end_s;
  if (!any_after) last_out = duration_s;
  out.recovery_s = std::max(0.0, last_out - fault_end_s + (last_out > -inf ? T : 0.0));
  return out;
}

std::vector<FaultOutcome> impedanceFaultMatrix(double duration_s) {
  std::vector<FaultOutcome> rows;
  const double start = 0.4 * duration_s, length = 0.5;
  for (auto c : {ImpedanceComponent::StiffnessObserver, ImpedanceComponent::LinkEkf, ImpedanceComponent::Decoupled,
                 ImpedanceComponent::Combined}) {
    for (FaultKind kind : allFaultKinds()) {
      FaultPlan plan;
      plan.seed = 11;
      plan.faults = {impedanceFault(kind, start, length)};
      const auto r = runImpedanceUnderFaults(c, plan, start + length, duration_s);
      FaultOutcome o;
      o.component = toString(c);
      o.fault = kind;
      o.recovery_s = r.recovery_s;
      o.survived = r.finite && r.recovery_s <= impedanceRecoveryBound_s(c);
      std::ostringstream d;
      d.precision(3);
      d << (r.finite ? "finite" : "NOT finite") << ", back within " << r.band * 100 << " % after " << r.recovery_s
        << " s, rejected " << r.rejected << ", resyncs " << r.resyncs;
      o.status = r.rejected ? "rejected_non_finite" : "ok";
      o.detail = d.str();
      rows.push_back(o);
    }
  }
  return rows;
}

}  // namespace bioaware::faults
