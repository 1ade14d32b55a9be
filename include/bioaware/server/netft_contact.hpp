// The Contact page fed by a real ATI Net F/T (devices::NetFtClient): a thread keeps the latest
// wrench; the server's 20 Hz tick runs the contact detection (6.14)-(6.16) on it, as
// `bioaware ftsense stream --netft` does, on the fingertip patch the sensor carries.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "bioaware/devices/netft.hpp"
#include "bioaware/server/contact_demo.hpp"

namespace bioaware::server {

struct NetFtContactOptions {
  devices::NetFtConfig netft;             ///< host, port, counts per force / torque, read timeout
  double min_force_N = 0.05;              ///< contact threshold (ftsense::ContactOptions)
  double sphere_radius_m = 0.010;         ///< the patch, a sphere ...
  Eigen::Vector3d sphere_centre_m{0.0, 0.0, 0.020};  ///< ... centred here in the sensor frame
  bool bias = false;                      ///< send the device's software bias before streaming
};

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
  std::unique_ptr<devices::NetFtClient> client_;
  mutable std::mutex mutex_;
  Eigen::Matrix<double, 6, 1> wrench_ = Eigen::Matrix<double, 6, 1>::Zero();
  std::uint32_t status_word_ = 0, ft_sequence_ = 0;
  double last_t_s_ = -1.0;  ///< steady-clock seconds of the latest record (-1: none yet)
  std::atomic<std::uint64_t> samples_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace bioaware::server
