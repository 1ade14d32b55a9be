// The dashboard's Contact page fed by a force/torque sensor on another PC: a WrenchStamped
// DDS topic (a bridge's /bioaware/ft/wrench, or any ROS 2 node's) subscribed on a thread; the
// server's 20 Hz tick detects the contact (6.14)-(6.16) on the latest wrench.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "bioaware/network/dds.hpp"
#include "bioaware/server/measured_contact.hpp"

namespace bioaware::network {

struct DdsContactOptions {
  std::string topic = "/bioaware/ft/wrench";  ///< ROS 2 topic of geometry_msgs/WrenchStamped
  int domain = 0;                             ///< DDS domain id
  double min_force_N = 0.05;                  ///< contact threshold
  double sphere_radius_m = 0.010;             ///< the patch the sensor carries ...
  Eigen::Vector3d sphere_centre_m{0.0, 0.0, 0.020};  ///< ... centred here in the sensor frame
};

/// Its messages are server::NetFtContact's with source "dds", topic, frame_id, publishers.
class DdsContact final : public server::MeasuredContact {
 public:
  /// Joins the domain and subscribes (InputError naming `topic` or `domain` on a bad value).
  explicit DdsContact(const DdsContactOptions& options);
  ~DdsContact() override;
  Json describe() const override;

 private:
  void readSome() override;
  void annotate(Json& out) const override;
  DdsContactOptions opt_;
  std::unique_ptr<Participant> pp_;
  std::unique_ptr<Reader<WrenchStampedMsg>> reader_;
  std::string frame_id_;  ///< of the latest sample (under the lock)
};

}  // namespace bioaware::network
