// The Contact page fed by a real ATI Net F/T (devices::NetFtClient): a thread keeps the latest
// wrench; the server's 20 Hz tick runs the contact detection (6.14)-(6.16) on it, as
// `bioaware ftsense stream --netft` does, on the fingertip patch the sensor carries.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "bioaware/devices/netft.hpp"
#include "bioaware/server/contact_demo.hpp"

namespace bioaware::server {

struct NetFtContactOptions {
  devices::NetFtConfig netft;             ///< host, port, counts per force / torque, read timeout
  double min_force_N = 0.05;              ///< contact threshold (ftsense::ContactOptions)
  double sphere_radius = 0.010;           ///< m: the patch, a sphere ...
  Eigen::Vector3d sphere_centre{0.0, 0.0, 0.020};  ///< m: ... centred here in the sensor frame
  bool bias = false;                      ///< send the device's software bias before streaming
};

/// The Contact page's message for a measured wrench w (N, N m; no truth): the patch sphere
/// (radius [m], centre [m] in the sensor frame), the contact detected by (6.14)-(6.16) above
/// min_force_N, and `stale` when the latest sample is older than 0.5 s. age_s < 0: no sample
/// yet (`status` then says `no_data`).
Json measuredContactJson(double t_s, const Eigen::Matrix<double, 6, 1>& w, double age_s, double min_force_N,
                         double sphere_radius, const Eigen::Vector3d& sphere_centre, const std::string& no_data);

class NetFtContact final : public ContactSource {
 public:
  /// Opens the UDP socket (InputError naming netft.host on a host that does not resolve).
  explicit NetFtContact(const NetFtContactOptions& options);
  ~NetFtContact() override;
  /// Starts streaming and the reader thread; stopThread() ends both (within the read timeout).
  void startThread();
  void stopThread();
  Json at(double t_s) override;
  Json describe() const override;
  /// Records received so far.
  std::uint64_t samples() const { return samples_.load(std::memory_order_relaxed); }

 private:
  void run();
  NetFtContactOptions opt_;
  std::unique_ptr<devices::NetFtStream> stream_;
  mutable std::mutex mutex_;
  Eigen::Matrix<double, 6, 1> wrench_ = Eigen::Matrix<double, 6, 1>::Zero();
  std::uint32_t status_word_ = 0, ft_sequence_ = 0;
  double last_t_ = -1.0;  ///< steady-clock seconds of the latest record (-1: none yet)
  std::atomic<std::uint64_t> samples_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace bioaware::server
