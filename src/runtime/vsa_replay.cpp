// VSA replay: simulate the experiment once, then feed its samples to the observer in real
// time (1 kHz), over and over with a fresh observer; each estimate with its truth to the ring.
#include "bioaware/runtime/vsa_replay.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "bioaware/core/stop.hpp"
#include "bioaware/impedance/evaluation.hpp"
#include "bioaware/impedance/impedance_observer.hpp"
#include "bioaware/impedance/simulator.hpp"
#include "impedance_point.hpp"

namespace bioaware::runtime {

struct VsaReplay::Replay {
  impedance::VsaExperiment experiment;
  impedance::SimulatedRun run;
  std::unique_ptr<impedance::ImpedanceObserver> observer;
  std::size_t index = 0;
  double t_offset_s = 0.0;

  /// The run simulated once; a fresh observer from its first sample.
  void restart() {
    if (run.log.empty()) run = impedance::simulate(experiment.model, experiment.simulation);
    observer = std::make_unique<impedance::ImpedanceObserver>(impedance::ObserverKind::Decoupled, experiment.improved);
    index = 0;
  }
};

VsaReplay::VsaReplay(const std::string& model_path)
    : name_(std::filesystem::path(model_path).stem().string()),
      replay_(std::make_unique<Replay>(Replay{impedance::loadVsaExperiment(model_path), {}, nullptr, 0, 0.0})),
      ring_(std::make_unique<Ring>()) {
  info_.name = "VSA (" + name_ + ")";
  info_.simulated = true;
  info_.controller = "impedance observer (ch. 3, decoupled, improved)";
  info_.rate_hz = 1.0 / replay_->experiment.simulation.sample_time_s;
}

VsaReplay::~VsaReplay() { stopThread(); }

bool VsaReplay::stepOnce() {
  Replay& r = *replay_;
  if (!r.observer) r.restart();
  if (r.index >= r.run.log.size()) {  // the run is over: again, later in time, with a fresh observer
    r.t_offset_s += r.run.log.back().t_s + r.experiment.simulation.sample_time_s;
    r.restart();
  }
  const impedance::ImpedanceSample& fed = r.run.log[r.index];
  const auto status = r.observer->step(fed);
  ++r.index;
  if (status != impedance::StepStatus::Ok) return false;
  const impedance::ImpedanceEstimate e = r.observer->estimate();
  // The truth at the sample the estimate describes (its t_s is already `lag` samples back).
  const long k = std::clamp(std::lround(e.t_s / r.experiment.simulation.sample_time_s), 0L,
                            long(r.run.stiffness_true_Nm_per_rad.size()) - 1);
  ImpedancePoint p = impedancePoint(e, fed, r.t_offset_s);
  p.stiffness_true_Nm_per_rad = r.run.stiffness_true_Nm_per_rad[std::size_t(k)];
  p.damping_true_Nms_per_rad = r.run.damping_true_Nms_per_rad;
  p.inertia_true_kgm2 = r.run.inertia_true_kgm2;
  ring_->push(p);  // full: the transport is not reading; the point is dropped (display only)
  return true;
}

int VsaReplay::replaySome(int samples) {
  int made = 0;
  for (int i = 0; i < samples; ++i) made += stepOnce();
  return made;
}

void VsaReplay::startThread() {
  if (thread_.joinable()) return;
  stop_.store(false);
  thread_ = std::thread([this] {
    if (!replay_->observer) replay_->restart();  // the simulation, on this thread, before the paced loop
    using clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<clock::duration>(
        std::chrono::duration<double>(replay_->experiment.simulation.sample_time_s));
    auto next = clock::now();
    while (!stop_.load(std::memory_order_acquire) && !stopRequested()) {
      next += period;
      std::this_thread::sleep_until(next);
      stepOnce();
      if (clock::now() - next > std::chrono::milliseconds(100)) next = clock::now();
    }
  });
}

void VsaReplay::stopThread() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

}  // namespace bioaware::runtime
