// The dashboard's second device: the simulated VSA of ch. 3 (impedance::simulate on a
// models/vsa/*.yaml experiment), replayed at 1 kHz through the (decoupled, improved) impedance observer
// on its own thread; estimate and truth go to the server through a lock-free ring.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "bioaware/impedance/evaluation.hpp"
#include "bioaware/impedance/impedance_observer.hpp"
#include "bioaware/server/spsc_ring.hpp"

namespace bioaware::server {

/// One observer step: the estimate and the truth at the time it describes (SI units).
struct ImpedancePoint {
  double t = 0.0;
  double stiffness_est = 0.0, stiffness_true = 0.0;  ///< N m/rad
  double damping_est = 0.0, damping_true = 0.0;      ///< N m s/rad (NaN while the EKF warms up)
  double inertia_est = 0.0, inertia_true = 0.0;      ///< kg m^2 (NaN while the EKF warms up)
  impedance::ImpedanceSample sample;                 ///< the sensors' sample just fed (t_s on the replay's clock)
};

class VsaReplay {
 public:
  using Ring = SpscRing<ImpedancePoint, 1 << 13>;
  /// Loads the experiment (throws InputError naming the file's field); simulates it on start.
  explicit VsaReplay(const std::string& model_path);
  ~VsaReplay();
  void startThread();
  void stopThread();
  bool pop(ImpedancePoint& p) { return ring_->pop(p); }
  const std::string& modelName() const { return name_; }
  /// Runs one pass over `samples` log samples without the thread (tests); returns the points made.
  int replaySome(int samples);

 private:
  void prepare();
  bool stepOnce();
  std::string name_;
  impedance::VsaExperiment experiment_;
  impedance::SimulatedRun run_;
  std::unique_ptr<impedance::ImpedanceObserver> observer_;
  std::size_t index_ = 0;
  double t_offset_ = 0.0;
  std::unique_ptr<Ring> ring_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace bioaware::server
