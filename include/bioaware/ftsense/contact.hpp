// Contact point detection from a force/torque measurement (thesis 6.2, ref. [81] Bicchi,
// Salisbury, Brock 1993): closed forms for quadrics and planes, Levenberg–Marquardt otherwise.
#pragma once

#include <Eigen/Core>
#include <limits>

#include "bioaware/ftsense/surface.hpp"

namespace bioaware::ftsense {

/// Why a wrench gave a contact or not. Real-time safe: no strings built, nothing thrown.
enum class ContactStatus {
  Contact,             ///< a contact centroid was found
  ForceBelowThreshold, ///< |f| < min_force_N: nothing touches the surface
  AxisMissesSurface,   ///< K = 0 would be needed and the wrench axis does not meet the surface
  NotPressing,         ///< the force cannot press into the surface (parallel to it, or pulling)
  NoConvergence,       ///< the iterative solver did not converge (general surfaces only)
  InvalidSurface,      ///< the surface is degenerate (singular A, non-positive size)
};

/// A short sentence saying what the status means (static storage).
const char* describe(ContactStatus status);

/// Measured wrench at the sensor origin, sensor frame: f in N, m in N·m.
struct Wrench {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
};

struct ContactOptions {
  double min_force_N = 1e-2;     ///< below this |f| there is no contact
  int max_iterations = 60;       ///< Levenberg–Marquardt iterations per start
  double tolerance = 1e-13;      ///< on the scaled residual (dimensionless)
  bool allow_iterative = true;   ///< superquadrics need it; false -> InvalidSurface
};

/// (6.14)-(6.15) with the physical convention m = c x f + q (the thesis prints p x c):
/// the contact centroid c (m, sensor frame), force p = f (N), normal torque q = K n (N·m).
struct ContactResult {
  ContactStatus status = ContactStatus::InvalidSurface;
  Eigen::Vector3d point = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< p = f
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< outward unit normal n(c)
  double normal_torque_N_m = 0.0;                    ///< K (q = K n)
  int iterations = 0;                                ///< 0 for the closed forms
  double residual = 0.0;  ///< |c x f + K n - m| / (|f| L) at the solution (dimensionless)
  bool contact() const { return status == ContactStatus::Contact; }
};

/// Contact on `surface` from the wrench `w` (sensor frame, sensor origin): closed form for
/// ellipsoids, spheres, cylinders and planes; Levenberg–Marquardt for superquadrics.
/// The solution kept is the one where the force presses into the surface (f . n < 0).
/// Allocates nothing; never throws.
ContactResult detectContact(const Surface& surface, const Wrench& w,
                            const ContactOptions& options = {});

/// Same, always by the iterative solver on S(c) = 0 (any shape: the check of the closed forms).
ContactResult detectContactIterative(const Surface& surface, const Wrench& w,
                                     const ContactOptions& options = {});

/// Closed forms in the surface's own frame (f, m about the origin of F, expressed in F).
ContactResult contactEllipsoid(const Ellipsoid& e, const Wrench& w_F, const ContactOptions& options);
ContactResult contactCylinder(const Cylinder& c, const Wrench& w_F, const ContactOptions& options);
ContactResult contactPlane(const Plane& p, const Wrench& w_F, const ContactOptions& options);
/// Levenberg–Marquardt on (6.14)-(6.15) and S(c) = 0 for any shape, in its own frame:
/// unknowns c and K, started from where the wrench axis enters the surface.
ContactResult contactIterative(const Shape& shape, const Wrench& w_F, const ContactOptions& options);

/// The wrench a contact (c, f, K) produces at the sensor origin: m = c x f + K n(c).
Wrench wrenchFromContact(const Surface& surface, const Eigen::Vector3d& c_S,
                         const Eigen::Vector3d& f_S, double K);

/// Outward unit normal of the surface at a point of it (sensor frame).
Eigen::Vector3d surfaceNormal(const Surface& surface, const Eigen::Vector3d& c_S);

}  // namespace bioaware::ftsense
