// The Contact page fed by a real ATI Net F/T (devices::NetFtStream): a thread keeps the latest
// wrench; the server's 20 Hz tick runs the contact detection (6.14)-(6.16) on it, as
// `bioaware ftsense stream --netft` does, on the fingertip patch the sensor carries.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "bioaware/devices/netft.hpp"
#include "bioaware/server/measured_contact.hpp"

namespace bioaware::server {

struct NetFtContactOptions {
  devices::NetFtConfig netft;             ///< host, port, counts per force / torque, read timeout
  double min_force_N = 0.05;              ///< contact threshold (ftsense::ContactOptions)
  double sphere_radius_m = 0.010;         ///< the patch, a sphere ...
  Eigen::Vector3d sphere_centre_m{0.0, 0.0, 0.020};  ///< ... centred here in the sensor frame
  bool bias = false;                      ///< send the device's software bias before streaming
};

class NetFtContact final : public MeasuredContact {
 public:
  /// Opens the UDP socket (InputError naming netft.host on a host that does not resolve).
  /// startThread() starts streaming and the reader; stopThread() ends it (within the read timeout).
  explicit NetFtContact(const NetFtContactOptions& options);
  ~NetFtContact() override;
  Json describe() const override;

 private:
  void starting() override;
  void readSome() override;
  void annotate(Json& out) const override;
  NetFtContactOptions opt_;
  std::unique_ptr<devices::NetFtStream> stream_;
  std::uint32_t status_word_ = 0, ft_sequence_ = 0;  ///< of the latest record (under the lock)
};

}  // namespace bioaware::server
