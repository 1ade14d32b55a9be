// The Contact page fed by a measured force/torque sensor (a Net F/T, a topic on DDS): a reader
// thread keeps the latest wrench; the server's 20 Hz tick detects the contact (6.14)-(6.16) on it.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "bioaware/server/contact_demo.hpp"

namespace bioaware::server {

/// The Contact page's message for a measured wrench w (N, N m; no truth): the patch sphere
/// (radius [m], centre [m] in the sensor frame), the contact detected by (6.14)-(6.16) above
/// min_force_N, and `stale` when the latest sample is older than 0.5 s. age_s < 0: no sample
/// yet (`status` then says `no_data`).
Json measuredContactJson(double t_s, const Eigen::Matrix<double, 6, 1>& w, double age_s, double min_force_N,
                         double sphere_radius_m, const Eigen::Vector3d& sphere_centre_m, const std::string& no_data);

/// A sensor read on a thread of its own. A subclass reads in readSome() and keeps each wrench
/// with keep(); its destructor must call stopThread() (the thread calls into it).
class MeasuredContact : public ContactSource {
 public:
  ~MeasuredContact() override;
  /// Calls starting(), then runs readSome() on a thread until stopThread() (which returns
  /// within one readSome()).
  void startThread();
  void stopThread();
  /// measuredContactJson of the latest wrench, with the subclass's annotate().
  Json at(double t_s) final;
  /// Samples kept so far.
  std::uint64_t samples() const { return samples_.load(std::memory_order_relaxed); }

 protected:
  /// The patch: a sphere of `sphere_radius_m` [m] at `sphere_centre_m` [m], the threshold [N];
  /// `no_data` is the status before the first sample.
  MeasuredContact(double min_force_N, double sphere_radius_m, const Eigen::Vector3d& sphere_centre_m, std::string no_data);
  /// On the reader thread: waits a bounded time (about 0.1 s) and keeps what arrived.
  virtual void readSome() = 0;
  /// Before the thread starts (the sensor's bias, its streaming request).
  virtual void starting() {}
  /// Adds the source's own fields to a message; called under the lock keep() takes.
  virtual void annotate(Json& out) const = 0;
  /// Keeps `w` as the latest wrench; `extra()` runs under the same lock (the source's fields).
  template <class F>
  void keep(const Eigen::Matrix<double, 6, 1>& w, F&& extra) {
    std::lock_guard<std::mutex> lock(mutex_);
    wrench_ = w;
    last_t_s_ = steadySeconds();
    extra();
    samples_.fetch_add(1, std::memory_order_relaxed);
  }

 private:
  static double steadySeconds();
  double min_force_N_, sphere_radius_m_;
  Eigen::Vector3d sphere_centre_m_;
  std::string no_data_;
  mutable std::mutex mutex_;
  Eigen::Matrix<double, 6, 1> wrench_ = Eigen::Matrix<double, 6, 1>::Zero();
  double last_t_s_ = -1.0;  ///< steady-clock seconds of the latest sample (-1: none yet)
  std::atomic<std::uint64_t> samples_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace bioaware::server
