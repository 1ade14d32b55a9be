// The closed forms of contact detection (thesis 6.14-6.16): ref. [81]'s for quadrics, our own for
// the cylinder and the plane, each on a surface compiled into the sensor frame.
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "contact_detail.hpp"

namespace bioaware::ftsense::detail {

// Ref. [81]: with c' = A c the ellipsoid becomes the sphere |c'| = R and, by
// (A x) x (A y) = det(A) A^-T (x x y), the equilibrium m = c x f + sigma A^T A c becomes
// m' = c' x f' + sigma' c' with f' = A f, m' = det(A) A^-T m, sigma' = det(A) sigma.
// Dotting and crossing with f' gives, for s = sigma'^2, R^2 s^2 + (R^2 |f'|^2 - |m'|^2) s
// - (f'.m')^2 = 0, and c' = (f' x m' + sigma' m' + t f') / (|f'|^2 + sigma'^2) with
// t = f'.c' = (f'.m') / sigma'. The force presses in (f . n < 0) iff t < 0. A pure force
// (f'.m' = 0, K = 0) is the limit sigma' = 0: t^2 = R^2 - |m'|^2/|f'|^2, still solved.
ContactStatus unitSphereContact(const Eigen::Vector3d& fp, const Eigen::Vector3d& mp, double R,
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
  const double t = -std::sqrt(t2);  // the pressing root
  const double sigma = D / t;
  cp = (fp.cross(mp) + sigma * mp + t * fp) / (F + sigma * sigma);
  return ContactStatus::Ok;
}

// A sphere about c0 is the case A = I/r' (r' = r - indentation): f' = f/r', m' = m/r'^2 with
// R = 1, i.e. the same solve on |c| = r' with f and m themselves. No rotation is needed.
Solved sphereContact(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w) {
  Solved s;
  const double r = k.size_m - indentation_m;
  const Eigen::Vector3d m = w.moment_Nm - k.center_m.cross(w.force_N);
  Eigen::Vector3d c;
  s.status = unitSphereContact(w.force_N, m, r, c);
  if (s.status != ContactStatus::Ok) return s;
  s.point_m = k.center_m + c;
  s.normal = c / r;
  return s;
}

// The ellipsoid in its principal axes W (sensor frame) and semi-axes a: A = diag(1/a) W^T,
// R = 1, so f' = (W^T f) / a, m' = det(A) A^-T m = (sign det W / (a1 a2 a3)) a .* (W^T m),
// c = W (a .* c') and n ~ A^T A c = W (c' ./ a): four products by W, no inverse. An
// indentation shrinks each semi-axis by the same length.
Solved ellipsoidContact(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w) {
  Solved s;
  const Eigen::Vector3d a = k.semi_axes_m.array() - indentation_m;
  const Eigen::Vector3d fW = k.axes.transpose() * w.force_N;
  const Eigen::Vector3d mW = k.axes.transpose() * (w.moment_Nm - k.center_m.cross(w.force_N));
  const Eigen::Vector3d fp = fW.cwiseQuotient(a);
  const Eigen::Vector3d mp = (k.axes_sign / (a[0] * a[1] * a[2])) * a.cwiseProduct(mW);
  Eigen::Vector3d cp;
  s.status = unitSphereContact(fp, mp, 1.0, cp);
  if (s.status != ContactStatus::Ok) return s;
  s.point_m = k.center_m + k.axes * a.cwiseProduct(cp);
  s.normal = (k.axes * cp.cwiseQuotient(a)).normalized();
  return s;
}

// Our closed form: q = K n is normal to the axis a, so a.m = (c x f).a fixes the distance of
// c from the plane (a, f_perp); |c_perp| = r and f.n < 0 fix c_perp; the two components of
// m normal to a are linear in (z, K). Written in the sensor frame about the axis point c0.
Solved cylinderContact(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w) {
  Solved s;
  const Eigen::Vector3d& a = k.direction;
  const Eigen::Vector3d& f = w.force_N;
  const Eigen::Vector3d m = w.moment_Nm - k.center_m.cross(f);
  const double fa = a.dot(f);
  const Eigen::Vector3d fperp = f - fa * a;
  const double fp = fperp.norm();
  if (!(fp > 1e-9 * f.norm())) {  // force along the axis
    s.status = ContactStatus::NotPressing;
    return s;
  }
  const Eigen::Vector3d e1 = fperp / fp, e2 = a.cross(e1);
  const double y = -a.dot(m) / fp;
  const double r = k.size_m - indentation_m;
  const double x2 = r * r - y * y;
  if (!(x2 > 1e-18 * r * r)) {
    s.status = x2 < 0.0 ? ContactStatus::AxisMissesSurface : ContactStatus::NotPressing;
    return s;
  }
  const double x = -std::sqrt(x2);  // f.n = fp x / r < 0: the force presses in
  const double K = r * (e1.dot(m) - fa * y) / x;
  const double z = (e2.dot(m) + fa * x - K * y / r) / fp;
  s.status = ContactStatus::Ok;
  s.point_m = k.center_m + x * e1 + y * e2 + z * a;
  s.normal = (x * e1 + y * e2) / r;
  return s;
}

// Our closed form: with m~ = m - d n x f and c = d n + u (u normal to n), the components of
// m~ normal to n give u = n x m~ / (n.f); K is what is left along n. d is the plane's offset
// from the sensor origin (precomputed), less the indentation.
Solved planeContact(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w) {
  Solved s;
  const Eigen::Vector3d& n = k.direction;
  const double fn = n.dot(w.force_N);
  if (!(fn < -1e-9 * w.force_N.norm())) {
    s.status = ContactStatus::NotPressing;
    return s;
  }
  const double d = k.size_m - indentation_m;
  const Eigen::Vector3d mt = w.moment_Nm - d * n.cross(w.force_N);
  s.status = ContactStatus::Ok;
  s.point_m = d * n + n.cross(mt) / fn;
  s.normal = n;
  return s;
}

}  // namespace bioaware::ftsense::detail

namespace bioaware::ftsense {

ContactResult contactEllipsoid(const Ellipsoid& e, const SurfaceWrench& w, const ContactOptions& options) {
  ContactResult out;
  const double detA = e.A.determinant();
  const double scaleA = e.A.cwiseAbs().maxCoeff();
  if (!(e.R > 0.0) || !(std::abs(detA) > 1e-12 * scaleA * scaleA * scaleA)) return out;  // InvalidSurface
  if (!(w.force_N.norm() >= options.min_force_N)) {
    out.status = ContactStatus::ForceBelowThreshold;
    return out;
  }
  const Eigen::Matrix3d Ainv = e.A.inverse();
  detail::Solved s;
  Eigen::Vector3d cp;
  s.status = detail::unitSphereContact(e.A * w.force_N, detA * Ainv.transpose() * w.moment_Nm, e.R, cp);
  if (s.status != ContactStatus::Ok) {
    out.status = s.status;
    return out;
  }
  s.point_m = Ainv * cp;
  s.normal = (e.A.transpose() * cp).normalized();  // A^T A c
  // Frame F is the sensor frame here: the wrench is already about F's origin.
  detail::finishContact({w.force_N, w.moment_Nm}, s, e.R * Ainv.norm(), options, out);
  return out;
}

}  // namespace bioaware::ftsense
