// The Ferrari–Canny ε quality (L1 metric): the radius of the largest origin-centred ball in
// the convex hull of the contacts' primitive wrenches (linearised friction cones), via qhull.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "bioaware/grasp/contact.hpp"

namespace bioaware::grasp {

struct FerrariCannyOptions {
  double friction_coefficient = 0.5;  ///< μ of every contact
  int cone_edges = 8;                 ///< edges of each linearised friction cone
  /// Moments are divided by this length (m) so forces and moments are comparable;
  /// ≤ 0: the largest distance of a contact from the object centre.
  double torque_scale_m = 0.0;
};

struct FerrariCannyResult {
  double epsilon = 0;          ///< in units of a unit normal force per contact (N/N)
  bool force_closure = false;  ///< origin strictly inside the hull
  std::string reason;          ///< why ε = 0, empty otherwise
  double torque_scale_m = 0;   ///< the scale used
  int primitive_wrenches = 0;
};

/// ε of the contacts about `o_P`. Hard and soft fingers use the friction cone (a soft
/// finger's torsional friction is ignored, which under-estimates ε); frictionless contacts
/// contribute their normal only.
FerrariCannyResult ferrariCannyEpsilon(const std::vector<Contact>& contacts, const Eigen::Vector3d& o_P,
                                       const FerrariCannyOptions& options = {});

/// The primitive wrenches (6 × m, moments already scaled) the hull is built on.
Eigen::MatrixXd primitiveWrenches(const std::vector<Contact>& contacts, const Eigen::Vector3d& o_P,
                                  const FerrariCannyOptions& options, double torque_scale_m);

}  // namespace bioaware::grasp
