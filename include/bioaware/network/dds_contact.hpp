// The dashboard's Contact page fed by a force/torque sensor on another PC: a WrenchStamped
// DDS topic (a bridge's /bioaware/ft/wrench, or any ROS 2 node's) subscribed on a thread; the
// server's 20 Hz tick detects the contact (6.14)-(6.16) on the latest wrench.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "bioaware/network/dds.hpp"
#include "bioaware/server/contact_demo.hpp"

namespace bioaware::network {

struct DdsContactOptions {
  std::string topic = "/bioaware/ft/wrench";  ///< ROS 2 topic of geometry_msgs/WrenchStamped
  int domain = 0;                             ///< DDS domain id
  double min_force_N = 0.05;                  ///< contact threshold
  double sphere_radius = 0.010;               ///< m: the patch the sensor carries ...
  Eigen::Vector3d sphere_centre{0.0, 0.0, 0.020};  ///< m: ... centred here in the sensor frame
};

class DdsContact final : public server::ContactSource {
 public:
  /// Joins the domain and subscribes (InputError naming `topic` or `domain` on a bad value).
  explicit DdsContact(const DdsContactOptions& options);
  ~DdsContact() override;
  void startThread();
  void stopThread();
  /// As server::NetFtContact's message, with source "dds", topic, frame_id, samples, publishers.
  Json at(double t_s) override;
  Json describe() const override;
  std::uint64_t samples() const { return samples_.load(std::memory_order_relaxed); }

 private:
  void run();
  DdsContactOptions opt_;
  std::unique_ptr<Participant> pp_;
  std::unique_ptr<Reader<WrenchStampedMsg>> reader_;
  mutable std::mutex mutex_;
  Eigen::Matrix<double, 6, 1> wrench_ = Eigen::Matrix<double, 6, 1>::Zero();
  std::string frame_id_;
  double last_t_ = -1.0;  ///< steady-clock seconds of the latest sample (-1: none yet)
  std::atomic<std::uint64_t> samples_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace bioaware::network
