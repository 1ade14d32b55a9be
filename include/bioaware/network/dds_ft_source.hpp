// A force/torque sensor on another PC as a session's F/T source (serve's ft_sensor: dds): a
// WrenchStamped DDS topic (a bridge's /bioaware/ft/wrench, or any ROS 2 node's), each sample
// taken as it arrives.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <string>

#include "bioaware/network/dds.hpp"
#include "bioaware/runtime/ft_source.hpp"
#include "bioaware/runtime/session_config.hpp"

namespace bioaware::network {

struct DdsFtOptions {
  std::string topic = "/bioaware/ft/wrench";  ///< ROS 2 topic of geometry_msgs/WrenchStamped
  int domain = 0;                             ///< DDS domain id
  double min_force_N = 0.05;                  ///< contact threshold
  double sphere_radius_m = 0.010;             ///< the patch the sensor carries ...
  Eigen::Vector3d sphere_centre_m{0.0, 0.0, 0.020};  ///< ... centred here in the sensor frame
};

class DdsFtSource final : public runtime::FtSource {
 public:
  /// Joins the domain and subscribes (InputError naming `topic` or `domain` on a bad value).
  explicit DdsFtSource(const DdsFtOptions& options);
  /// The next sample on the topic, waiting at most 0.1 s; stamped with the message's header.
  runtime::FtRead next(runtime::FtSample& out) override;
  const runtime::FtSourceInfo& info() const override { return info_; }
  const ftsense::Surface& patch() const override { return patch_; }
  double minForce_N() const override { return options_.min_force_N; }
  /// topic, frame_id (of the latest message), publishers (matched now).
  Json annotations() const override;

 private:
  DdsFtOptions options_;
  runtime::FtSourceInfo info_;
  ftsense::Surface patch_;
  std::unique_ptr<Participant> pp_;
  std::unique_ptr<Reader<WrenchStampedMsg>> reader_;
  runtime::FtSample pending_[16];  ///< a take's samples beyond the first, delivered next
  int pending_n_ = 0, pending_at_ = 0;
  mutable std::mutex mutex_;  ///< guards frame_id_
  std::string frame_id_;
  std::uint32_t sequence_ = 0;
};

/// The session's F/T factory for ft_sensor: dds (runtime::TransportOptions::ft_factory).
std::unique_ptr<runtime::FtSource> ddsFtSource(const runtime::SessionConfig& config);

}  // namespace bioaware::network
