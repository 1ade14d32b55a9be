// A second live session: the simulated VSA of ch. 3 (impedance::simulate on a models/vsa/*.yaml
// experiment), replayed at 1 kHz through the (decoupled, improved) impedance observer on its own
// thread; estimate and truth go to a transport (the dashboard) through a lock-free ring.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "bioaware/runtime/spsc_ring.hpp"

namespace bioaware::runtime {

/// One observer step: the estimate and the truth at the time it describes (SI units).
struct ImpedancePoint {
  double t_s = 0.0;
  double stiffness_est_Nm_per_rad = 0.0, stiffness_true_Nm_per_rad = 0.0;
  double damping_est_Nms_per_rad = 0.0, damping_true_Nms_per_rad = 0.0;  ///< est NaN while the EKF warms up
  double inertia_est_kgm2 = 0.0, inertia_true_kgm2 = 0.0;                ///< est NaN while the EKF warms up
  /// The sensors' sample just fed to the observer (the estimate describes one `lag` back):
  /// its time on the replay's clock, link and motor angles (3.10), spring and motor torques.
  double sample_t_s = 0.0;
  double q_rad = 0.0, theta1_rad = 0.0, theta2_rad = 0.0;
  double tau_spring_Nm = 0.0, tau1_Nm = 0.0, tau2_Nm = 0.0;
};

class VsaReplay {
 public:
  using Ring = SpscRing<ImpedancePoint, 1 << 13>;
  /// Loads the experiment (throws InputError naming the file's field); simulates it on start.
  explicit VsaReplay(const std::string& model_path);
  ~VsaReplay();
  /// Starts the replay thread; it ends on stopThread() or within a sample of a process-wide
  /// stop request (bioaware::stopRequested()).
  void startThread();
  void stopThread();
  bool pop(ImpedancePoint& p) { return ring_->pop(p); }
  const std::string& modelName() const { return name_; }
  /// Runs one pass over `samples` log samples without the thread (tests); returns the points made.
  int replaySome(int samples);

 private:
  bool stepOnce();
  std::string name_;
  struct Replay;  // the experiment, its simulated run and the observer (impedance's types)
  std::unique_ptr<Replay> replay_;
  std::unique_ptr<Ring> ring_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace bioaware::runtime
