// The pieces the contact solvers of src/ftsense share (not installed): the geometry one
// solver finds, and the force split every result is finished with.
#pragma once

#include <algorithm>
#include <cmath>

#include "bioaware/ftsense/contact.hpp"

namespace bioaware::ftsense::detail {

/// What a solver found on the (indented) surface, sensor frame.
struct Solved {
  ContactStatus status = ContactStatus::InvalidSurface;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< outward unit
  int iterations = 0;
};

/// Fixed-point steps of a soft pad before NoConvergence.
constexpr int kMaxPadSteps = 50;

/// Newton's method from the enclosing ellipsoid's closed form, in the superquadric's frame F
/// (result in F); Levenberg–Marquardt (contactIterative) when Newton does not get there.
Solved superquadricContact(const Superquadric& q, double enclosing_scale, const SurfaceWrench& w_F,
                           const ContactOptions& options);
/// The scale s of the smallest ellipsoid of semi-axes s a that holds the superquadric.
double enclosingScale(const Superquadric& q);

/// The sphere-form solve shared by the sphere, the ellipsoid and the superquadric's start
/// (ref. [81]): m' = c' x f' + sigma' c' on |c'| = R. Returns the status; c' on success.
/// Inline: it is the hot path of every closed form.
// Ref. [81]: with c' = A c the ellipsoid becomes the sphere |c'| = R and, by
// (A x) x (A y) = det(A) A^-T (x x y), the equilibrium m = c x f + sigma A^T A c becomes
// m' = c' x f' + sigma' c' with f' = A f, m' = det(A) A^-T m, sigma' = det(A) sigma.
// Dotting and crossing with f' gives, for s = sigma'^2, R^2 s^2 + (R^2 |f'|^2 - |m'|^2) s
// - (f'.m')^2 = 0, and c' = (f' x m' + sigma' m' + t f') / (|f'|^2 + sigma'^2) with
// t = f'.c' = (f'.m') / sigma'. The force presses in (f . n < 0) iff t < 0. A pure force
// (f'.m' = 0, K = 0) is the limit sigma' = 0: t^2 = R^2 - |m'|^2/|f'|^2, still solved.
inline ContactStatus unitSphereContact(const Eigen::Vector3d& fp, const Eigen::Vector3d& mp, double R,
                                Eigen::Vector3d& cp) {
  const double R2 = R * R;
  const double F = fp.squaredNorm(), M = mp.squaredNorm(), D = fp.dot(mp);
  const double b = M - R2 * F;
  const double disc = std::sqrt(b * b + 4.0 * R2 * D * D);
  // t^2 = D^2 / s, written without cancellation on either sign of b.
  const double t2 = b < 0.0 ? 0.5 * (disc - b) : (disc + b > 0.0 ? 2.0 * R2 * D * D / (disc + b) : 0.0);
  if (!(t2 > 1e-24 * R2 * F)) {
    // f.m = 0 (K = 0) and the wrench axis does not cross the ellipsoid (or only touches it).
    return b > 1e-12 * R2 * F ? ContactStatus::AxisMissesSurface : ContactStatus::NotPressing;
  }
  // The pressing root t = -sqrt(t2), sigma' = D / t = -D |t| / t2: multiplying numerator and
  // denominator by t2 leaves a single division, c' = (t2 f' x m' - D |t| m' - |t| t2 f') /
  // (|f'|^2 t2 + D^2) (the latency of the hot path is its square roots and divisions).
  const double at = std::sqrt(t2);
  cp = (t2 * fp.cross(mp) - (D * at) * mp - (at * t2) * fp) / (F * t2 + D * D);
  return ContactStatus::Ok;
}

/// Fills `out` from the point and normal: K = (m - c x f) . n (6.14)-(6.15), the residual, the
/// normal/tangential split and the friction cone. `length_m` scales the residual.
inline void finishContact(const SensorWrench& w, const Solved& s, double length_m, const ContactOptions& options,
                   ContactResult& out) {
  const Eigen::Vector3d& f = w.force_N;
  const Eigen::Vector3d& n = s.normal;
  out.status = ContactStatus::Ok;
  out.point_m = s.point_m;
  out.force_N = f;
  out.normal = n;
  const Eigen::Vector3d q = w.moment_Nm - s.point_m.cross(f);  // (6.14) with m = c x f + q
  out.normal_torque_Nm = q.dot(n);                             // (6.15) q = K n
  // Independent of each other (they overlap in the pipeline): the residual, f_n and f_t, with
  // f_t^2 = |f|^2 - f_n^2 (n is a unit vector).
  const double F = f.squaredNorm();
  out.residual = std::sqrt((q - out.normal_torque_Nm * n).squaredNorm() / (F * length_m * length_m));
  out.normal_force_N = -f.dot(n);
  out.tangential_force_N = std::sqrt(std::max(0.0, F - out.normal_force_N * out.normal_force_N));
  out.torsion_Nm = std::abs(out.normal_torque_Nm);
  out.friction_ratio = out.tangential_force_N / out.normal_force_N;
  if (std::isfinite(options.friction_coefficient)) {
    out.inside_friction_cone = out.friction_ratio <= options.friction_coefficient;  // Coulomb
  }
  out.iterations = s.iterations;
}


}  // namespace bioaware::ftsense::detail
