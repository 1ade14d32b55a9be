// The dashboard's Contact view (ch. 6): a simulated F/T sensor under a spherical fingertip
// patch, a contact wandering over it with a varying force, and the contact point found from
// the noisy wrench by ftsense::detectContact (6.14)-(6.16).
#pragma once

#include <random>

#include "bioaware/core/json.hpp"

namespace bioaware::server {

class ContactDemo {
 public:
  explicit ContactDemo(std::uint64_t seed = 1) : rng_(seed) {}
  /// The state at time t [s]: {"type":"contact", sphere, true and detected point, force, normal,
  /// status, error}. Lengths in mm, forces in N.
  Json at(double t_s);

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace bioaware::server
