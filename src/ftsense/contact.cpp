// Contact centroid from a wrench: the closed forms of ref. [81] for quadrics, our own for
// the plane and the cylinder, and the dispatch over the surface's pose (thesis 6.14-6.16).
#include "bioaware/ftsense/contact.hpp"

#include <Eigen/LU>
#include <Eigen/Geometry>
#include <cmath>

namespace bioaware::ftsense {

const char* describe(ContactStatus status) {
  switch (status) {
    case ContactStatus::Contact: return "contact";
    case ContactStatus::ForceBelowThreshold: return "force below the contact threshold";
    case ContactStatus::AxisMissesSurface:
      return "the wrench cannot come from a contact on this surface (the wrench axis misses it)";
    case ContactStatus::NotPressing:
      return "the force does not press into the surface (parallel to it or pulling away)";
    case ContactStatus::NoConvergence: return "the iterative contact solver did not converge";
    case ContactStatus::InvalidSurface: return "degenerate surface (singular shape or non-positive size)";
  }
  return "unknown";
}

namespace {

/// Fills normal, K and the residual once the point c (frame F) is known.
void finish(const Shape& shape, const Wrench& w, const Eigen::Vector3d& c, ContactResult& out) {
  Eigen::Vector3d g;
  surfaceFunction(shape, c, &g);
  out.status = ContactStatus::Contact;
  out.point = c;
  out.force = w.f;
  out.normal = g.normalized();
  const Eigen::Vector3d q = w.m - c.cross(w.f);  // (6.14) with m = c x f + q
  out.normal_torque_N_m = q.dot(out.normal);         // (6.15) q = K n
  const double scale = w.f.norm() * characteristicLength(shape);
  out.residual = (q - out.normal_torque_N_m * out.normal).norm() / scale;
}

ContactResult refused(ContactStatus s) {
  ContactResult r;
  r.status = s;
  return r;
}

}  // namespace

// Ref. [81]: with c' = A c the ellipsoid becomes the sphere |c'| = R and, by
// (A x) x (A y) = det(A) A^-T (x x y), the equilibrium m = c x f + sigma A^T A c becomes
// m' = c' x f' + sigma' c' with f' = A f, m' = det(A) A^-T m, sigma' = det(A) sigma.
// Dotting and crossing with f' gives, for s = sigma'^2, R^2 s^2 + (R^2 |f'|^2 - |m'|^2) s
// - (f'.m')^2 = 0, and c' = (f' x m' + sigma' m' + t f') / (|f'|^2 + sigma'^2) with
// t = f'.c' = (f'.m') / sigma'. The force presses in (f . n < 0) iff t < 0.
ContactResult contactEllipsoid(const Ellipsoid& e, const Wrench& w, const ContactOptions& options) {
  if (!(e.R_m > 0.0)) return refused(ContactStatus::InvalidSurface);
  const double detA = e.A.determinant();
  const double scaleA = e.A.cwiseAbs().maxCoeff();
  if (!(std::abs(detA) > 1e-12 * scaleA * scaleA * scaleA)) return refused(ContactStatus::InvalidSurface);
  if (!(w.f.norm() >= options.min_force_N)) return refused(ContactStatus::ForceBelowThreshold);
  const Eigen::Matrix3d Ainv = e.A.inverse();
  const Eigen::Vector3d fp = e.A * w.f;
  const Eigen::Vector3d mp = detA * Ainv.transpose() * w.m;
  const double R2 = e.R_m * e.R_m;
  const double F = fp.squaredNorm(), M = mp.squaredNorm(), D = fp.dot(mp);
  const double b = M - R2 * F;
  const double disc = std::sqrt(b * b + 4.0 * R2 * D * D);
  // t^2 = D^2 / s, written without cancellation on either sign of b.
  const double t2 = b < 0.0 ? 0.5 * (disc - b) : (disc + b > 0.0 ? 2.0 * R2 * D * D / (disc + b) : 0.0);
  if (!(t2 > 1e-24 * R2 * F)) {
    // f.m = 0 (K = 0) and the wrench axis does not cross the ellipsoid (or only touches it).
    return refused(b > 1e-12 * R2 * F ? ContactStatus::AxisMissesSurface : ContactStatus::NotPressing);
  }
  const double t = -std::sqrt(t2);  // the pressing root
  const double sigma = D / t;
  const Eigen::Vector3d cp = (fp.cross(mp) + sigma * mp + t * fp) / (F + sigma * sigma);
  ContactResult out;
  finish(e, w, Ainv * cp, out);
  return out;
}

// Our closed form: q = K n is normal to the axis a, so a.m = (c x f).a fixes the distance of
// c from the plane (a, f_perp); |c_perp| = r and f.n < 0 fix c_perp; the two components of
// m normal to a are linear in (z, K).
ContactResult contactCylinder(const Cylinder& cyl, const Wrench& w, const ContactOptions& options) {
  if (!(cyl.radius_m > 0.0) || std::abs(cyl.axis.norm() - 1.0) > 1e-9) {
    return refused(ContactStatus::InvalidSurface);
  }
  const double fnorm = w.f.norm();
  if (!(fnorm >= options.min_force_N)) return refused(ContactStatus::ForceBelowThreshold);
  const Eigen::Vector3d& a = cyl.axis;
  const double fa = a.dot(w.f);
  const Eigen::Vector3d fperp = w.f - fa * a;
  const double fp = fperp.norm();
  if (!(fp > 1e-9 * fnorm)) return refused(ContactStatus::NotPressing);  // force along the axis
  const Eigen::Vector3d e1 = fperp / fp, e2 = a.cross(e1);
  const double y = -a.dot(w.m) / fp;
  const double r = cyl.radius_m;
  const double x2 = r * r - y * y;
  if (!(x2 > 1e-18 * r * r)) {
    return refused(x2 < 0.0 ? ContactStatus::AxisMissesSurface : ContactStatus::NotPressing);
  }
  const double x = -std::sqrt(x2);  // f.n = fp x / r < 0: the force presses in
  const double K = r * (e1.dot(w.m) - fa * y) / x;
  const double z = (e2.dot(w.m) + fa * x - K * y / r) / fp;
  ContactResult out;
  finish(cyl, w, x * e1 + y * e2 + z * a, out);
  return out;
}

// Our closed form: with m~ = m - d n x f and c = d n + u (u normal to n), the components of
// m~ normal to n give u = n x m~ / (n.f); K is what is left along n.
ContactResult contactPlane(const Plane& p, const Wrench& w, const ContactOptions& options) {
  if (std::abs(p.normal.norm() - 1.0) > 1e-9) return refused(ContactStatus::InvalidSurface);
  const double fnorm = w.f.norm();
  if (!(fnorm >= options.min_force_N)) return refused(ContactStatus::ForceBelowThreshold);
  const Eigen::Vector3d& n = p.normal;
  const double fn = n.dot(w.f);
  if (!(fn < -1e-9 * fnorm)) return refused(ContactStatus::NotPressing);
  const Eigen::Vector3d mt = w.m - p.offset_m * n.cross(w.f);
  const Eigen::Vector3d u = n.cross(mt) / fn;
  ContactResult out;
  finish(p, w, p.offset_m * n + u, out);
  return out;
}

namespace {

Wrench toSurfaceFrame(const Pose& X, const Wrench& w) {
  Wrench out;
  out.f = X.R_SF.transpose() * w.f;
  out.m = X.R_SF.transpose() * (w.m - X.p_SF.cross(w.f));
  return out;
}

void toSensorFrame(const Pose& X, ContactResult& r) {
  if (!r.contact()) return;
  r.point = X.R_SF * r.point + X.p_SF;
  r.force = X.R_SF * r.force;
  r.normal = X.R_SF * r.normal;
}

struct ClosedForm {
  const Wrench& w;
  const ContactOptions& o;
  ContactResult operator()(const Ellipsoid& e) const { return contactEllipsoid(e, w, o); }
  ContactResult operator()(const Sphere& s) const {
    Ellipsoid e;
    e.R_m = s.radius_m;
    return contactEllipsoid(e, w, o);
  }
  ContactResult operator()(const Cylinder& c) const { return contactCylinder(c, w, o); }
  ContactResult operator()(const Plane& p) const { return contactPlane(p, w, o); }
  ContactResult operator()(const Superquadric&) const { return ContactResult{}; }
};



}  // namespace

ContactResult detectContact(const Surface& surface, const Wrench& w, const ContactOptions& options) {
  const Wrench wF = toSurfaceFrame(surface.X_SF, w);
  ContactResult r;
  if (std::holds_alternative<Superquadric>(surface.shape)) {
    if (!options.allow_iterative) return refused(ContactStatus::InvalidSurface);
    r = contactIterative(surface.shape, wF, options);
  } else {
    r = std::visit(ClosedForm{wF, options}, surface.shape);
  }
  toSensorFrame(surface.X_SF, r);
  return r;
}

ContactResult detectContactIterative(const Surface& surface, const Wrench& w,
                                     const ContactOptions& options) {
  ContactResult r = contactIterative(surface.shape, toSurfaceFrame(surface.X_SF, w), options);
  toSensorFrame(surface.X_SF, r);
  return r;
}

Wrench wrenchFromContact(const Surface& surface, const Eigen::Vector3d& c_S,
                         const Eigen::Vector3d& f_S, double K) {
  Wrench w;
  w.f = f_S;
  w.m = c_S.cross(f_S) + K * surfaceNormal(surface, c_S);  // m = c x f + K n
  return w;
}

Eigen::Vector3d surfaceNormal(const Surface& surface, const Eigen::Vector3d& c_S) {
  const Eigen::Vector3d c_F = surface.X_SF.R_SF.transpose() * (c_S - surface.X_SF.p_SF);
  Eigen::Vector3d g;
  surfaceFunction(surface.shape, c_F, &g);
  return surface.X_SF.R_SF * g.normalized();
}

}  // namespace bioaware::ftsense
