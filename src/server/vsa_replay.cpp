// VSA replay: simulate the experiment once, then feed its samples to the observer in real
// time (1 kHz), over and over with a fresh observer; each estimate with its truth to the ring.
#include "bioaware/server/vsa_replay.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "bioaware/impedance/simulator.hpp"

namespace bioaware::server {

VsaReplay::VsaReplay(const std::string& model_path)
    : name_(std::filesystem::path(model_path).stem().string()),
      experiment_(impedance::loadVsaExperiment(model_path)),
      ring_(std::make_unique<Ring>()) {}

VsaReplay::~VsaReplay() { stopThread(); }

void VsaReplay::prepare() {
  if (run_.log.empty()) run_ = impedance::simulate(experiment_.model, experiment_.simulation);
  observer_ = std::make_unique<impedance::ImpedanceObserver>(impedance::ObserverKind::Decoupled, experiment_.improved);
  index_ = 0;
}

bool VsaReplay::stepOnce() {
  if (index_ >= run_.log.size()) {  // the run is over: again, later in time, with a fresh observer
    t_offset_ += run_.log.back().t_s + experiment_.simulation.sample_time_s;
    prepare();
  }
  const auto status = observer_->step(run_.log[index_]);
  ++index_;
  if (status != impedance::StepStatus::Ok) return false;
  const impedance::ImpedanceEstimate e = observer_->estimate();
  // The truth at the sample the estimate describes (its t_s is already `lag` samples back).
  const long k = std::clamp(std::lround(e.t_s / experiment_.simulation.sample_time_s), 0L,
                            long(run_.stiffness_true_Nm_per_rad.size()) - 1);
  ImpedancePoint p;
  p.t = t_offset_ + e.t_s;
  p.stiffness_est = e.stiffness_Nm_per_rad;
  p.stiffness_true = run_.stiffness_true_Nm_per_rad[std::size_t(k)];
  p.damping_est = e.damping_Nms_per_rad;
  p.damping_true = run_.damping_true_Nms_per_rad;
  p.inertia_est = e.inertia_kgm2;
  p.inertia_true = run_.inertia_true_kgm2;
  p.sample = run_.log[index_ - 1];
  p.sample.t_s += t_offset_;
  ring_->push(p);  // full: the server is not reading; the point is dropped (display only)
  return true;
}

int VsaReplay::replaySome(int samples) {
  if (!observer_) prepare();
  int made = 0;
  for (int i = 0; i < samples; ++i) made += stepOnce();
  return made;
}

void VsaReplay::startThread() {
  if (thread_.joinable()) return;
  stop_.store(false);
  thread_ = std::thread([this] {
    if (!observer_) prepare();
    using clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<clock::duration>(
        std::chrono::duration<double>(experiment_.simulation.sample_time_s));
    auto next = clock::now();
    while (!stop_.load(std::memory_order_acquire)) {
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

}  // namespace bioaware::server
