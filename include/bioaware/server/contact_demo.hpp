// The dashboard's Contact view (ch. 6): a simulated F/T sensor under a spherical fingertip
// patch, a contact wandering over it with a varying force, and the contact point found from
// the noisy wrench by ftsense::contact (6.14)-(6.16).
#pragma once

#include <random>

#include "bioaware/core/json.hpp"
#include "bioaware/ftsense/contact.hpp"

namespace bioaware::server {

/// What feeds the Contact page: a "contact" message at time t [s] (sphere, force, detected
/// point and normal when found, the true point and error when known). Lengths mm, forces N.
/// Called on the server's thread at 20 Hz.
class ContactSource {
 public:
  virtual ~ContactSource() = default;
  virtual Json at(double t_s) = 0;
  /// The sensor as listed in hello.devices.
  virtual Json describe() const = 0;
};

class ContactDemo final : public ContactSource {
 public:
  explicit ContactDemo(std::uint64_t seed = 1) : rng_(seed) {}
  /// The fingertip patch: a sphere of 10 mm centred 20 mm above the sensor origin.
  static ftsense::Surface patch();
  /// What the simulated sensor reads at t [s]: the wrench (N, N m, with noise) of the contact
  /// wandering over the cap, its force scaled by `force_scale` (0: released, noise only), and
  /// the true contact point [m].
  ftsense::SensorWrench measure(double t_s, double force_scale, Eigen::Vector3d* true_point);
  /// The state at time t [s]: {"type":"contact", sphere, true and detected point, force, normal,
  /// status, error}. Lengths in mm, forces in N.
  Json at(double t_s) override;
  Json describe() const override;

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace bioaware::server
