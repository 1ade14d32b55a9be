// The pieces the contact solvers of src/ftsense share (not installed): the geometry one
// solver finds, and the force split every result is finished with.
#pragma once

#include "bioaware/ftsense/contact.hpp"

namespace bioaware::ftsense::detail {

/// What a solver found on the (indented) surface, sensor frame.
struct Solved {
  ContactStatus status = ContactStatus::InvalidSurface;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< outward unit
  int iterations = 0;
};

/// Closed forms on the compiled surface shrunk by `indentation_m` (sensor frame, wrench about
/// the sensor origin; |f| already checked against the threshold). Allocate nothing.
Solved sphereContact(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w);
Solved ellipsoidContact(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w);
Solved cylinderContact(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w);
Solved planeContact(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w);
/// Newton's method from the enclosing ellipsoid's closed form, in the superquadric's frame F
/// (result in F); Levenberg–Marquardt (contactIterative) when Newton does not get there.
Solved superquadricContact(const Superquadric& q, double enclosing_scale, const SurfaceWrench& w_F,
                           const ContactOptions& options);
/// The scale s of the smallest ellipsoid of semi-axes s a that holds the superquadric.
double enclosingScale(const Superquadric& q);

/// The sphere-form solve shared by the sphere and the ellipsoid (ref. [81]): m' = c' x f' +
/// sigma' c' on |c'| = R. Returns the status; c' on success.
ContactStatus unitSphereContact(const Eigen::Vector3d& fp, const Eigen::Vector3d& mp, double R,
                                Eigen::Vector3d& cp);

/// Fills `out` from the point and normal: K = (m - c x f) . n (6.14)-(6.15), the residual, the
/// normal/tangential split and the friction cone. `length_m` scales the residual.
void finishContact(const SensorWrench& w, const Solved& s, double length_m, const ContactOptions& options,
                   ContactResult& out);

}  // namespace bioaware::ftsense::detail
