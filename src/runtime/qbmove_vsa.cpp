// The live qbmove: read, rebuild Sigma from the motor equations, observe, publish.
#include "bioaware/runtime/qbmove_vsa.hpp"

#include <cmath>

#include "bioaware/core/stop.hpp"
#include "bioaware/devices/qbmove_reader.hpp"
#include "impedance_point.hpp"

namespace bioaware::runtime {

QbmoveVsa::QbmoveVsa(const QbmoveDeviceModel& model, const QbLinkConfig& link, bool excite)
    : model_(model), excite_(excite), ring_(std::make_unique<Ring>()) {
  device_info_ = openQbDevice(device_, link, "qbmove", "qbmove");
  model_.improved.sample_time_s = 1.0 / model_.read_rate_hz;
  model_.improved.spring_torque = impedance::SpringTorqueSource::Sensor;  // the rebuilt Sigma below
  info_.name = "qbmove";
  info_.simulated = false;
  info_.controller = std::string("impedance observer (ch. 3, decoupled, improved)") + (excite ? ", excited" : "");
  info_.link = link.port + " id " + std::to_string(link.id);
  info_.rate_hz = model_.read_rate_hz;
}

QbmoveVsa::~QbmoveVsa() { stopThread(); }

void QbmoveVsa::startThread() {
  if (thread_.joinable()) return;
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
}

void QbmoveVsa::stopThread() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void QbmoveVsa::run() {
  const double T = model_.improved.sample_time_s, kt = model_.torque_constant_Nm_per_A;
  const impedance::VsaModel& v = model_.vsa;
  impedance::ImpedanceObserver observer(impedance::ObserverKind::Decoupled, model_.improved);
  // The motor angles' and torques' filters (the rebuilt Sigma, its time half a window back).
  impedance::DerivativeFilter f1(model_.improved.derivative, T), f2(model_.improved.derivative, T),
      ft1(model_.improved.derivative, T), ft2(model_.improved.derivative, T), fq(model_.improved.derivative, T);
  devices::QbmoveReader reader(device_, model_.read_rate_hz);
  // One sample through the filters, Sigma rebuilt, the observer; its point to the ring.
  const auto feed = [&](const devices::QbmoveSample& x, double t) {
    f1.push(x.theta1_rad);
    f2.push(x.theta2_rad);
    ft1.push(kt * x.current1_A);
    ft2.push(kt * x.current2_A);
    fq.push(x.q_rad);
    if (!f1.ready()) return;
    impedance::ImpedanceSample fed;
    fed.t_s = t - f1.lag() * T;
    fed.q_rad = fq.value(0);
    fed.theta1_rad = f1.value(0);
    fed.theta2_rad = f2.value(0);
    fed.tau1_Nm = ft1.value(0);
    fed.tau2_Nm = ft2.value(0);
    // (3.36), motor lines: K_i = B_i theta_i'' + D_i theta_i' - tau_i; Sigma = K1 + K2.
    fed.tau_spring_Nm = v.B1_kg_m2 * f1.value(2) + v.D1_N_m_s_per_rad * f1.value(1) - fed.tau1_Nm + v.B2_kg_m2 * f2.value(2) +
                        v.D2_N_m_s_per_rad * f2.value(1) - fed.tau2_Nm;
    fed.tau_ext_Nm = 0.0;  // the shaft is free (a load on it would be its own sensor)
    if (observer.step(fed) != impedance::StepStatus::Ok) return;
    // A real device: no truth (NaN).
    const ImpedancePoint p = impedancePoint(observer.estimate(), fed, 0.0);
    ring_->push(p);  // full: the transport is not reading; the point is dropped (display only)
  };
  last_status_.store(device_.activate(true));
  reader.start();
  std::uint64_t first = 0;
  bool have_first = false;
  devices::QbmoveSample s, prev;
  while (!stop_.load(std::memory_order_acquire) && !stopRequested()) {
    const devices::QbStatus st = reader.read(s);
    last_status_.store(st, std::memory_order_relaxed);
    if (st != devices::QbStatus::Ok) {
      failures_.fetch_add(1, std::memory_order_relaxed);
      if (st == devices::QbStatus::Disconnected) sleepUnlessStopped(std::chrono::milliseconds(100));
      continue;
    }
    samples_.fetch_add(1, std::memory_order_relaxed);
    if (!have_first) {
      first = s.index;
      have_first = true;
      origin_s_.store(s.t_s, std::memory_order_release);
    } else if (s.index == prev.index + 2) {
      // One period missed (a late read on a loaded machine): its sample is the mean of its
      // neighbours, so that the filters' even sampling holds. A longer gap restarts them (and
      // the observer resynchronises on the time jump).
      devices::QbmoveSample mid = prev;
      mid.q_rad = 0.5 * (prev.q_rad + s.q_rad);
      mid.theta1_rad = 0.5 * (prev.theta1_rad + s.theta1_rad);
      mid.theta2_rad = 0.5 * (prev.theta2_rad + s.theta2_rad);
      mid.current1_A = 0.5 * (prev.current1_A + s.current1_A);
      mid.current2_A = 0.5 * (prev.current2_A + s.current2_A);
      mid.index = prev.index + 1;
      feed(mid, double(mid.index - first) * T);
    } else if (s.index > prev.index + 2) {
      for (auto* f : {&f1, &f2, &ft1, &ft2, &fq}) f->reset();
    }
    const double t = double(s.index - first) * T;  // the schedule's even times
    if (excite_) {
      const auto ref = model_.excitation.at(t);
      std::int16_t r1 = 0, r2 = 0;
      if (device_.radToTicks(ref[0], r1) && device_.radToTicks(ref[1], r2)) device_.setInputs(r1, r2);
    }
    feed(s, t);
    prev = s;
  }
  device_.activate(false);  // the session is over: motors off
}

}  // namespace bioaware::runtime
