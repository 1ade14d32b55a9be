// Contact detection on a compiled surface (thesis 6.14-6.16), the hot path in one translation
// unit: the closed forms in the sensor frame, the dispatch, and a soft pad's fixed point.
#include "bioaware/ftsense/contact.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "contact_detail.hpp"

namespace bioaware::ftsense {
namespace {

using detail::Solved;
using detail::unitSphereContact;

// A sphere about c0 is the case A = I/r' (r' = r - indentation): f' = f/r', m' = m/r'^2 with
// R = 1, i.e. the same solve on |c| = r' with f and m themselves. No rotation is needed.
Solved sphereClosedForm(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w) {
  Solved s;
  const double r = k.size_m - indentation_m;
  const Eigen::Vector3d m = w.moment_Nm - k.center_m.cross(w.force_N);
  Eigen::Vector3d c;
  s.status = unitSphereContact(w.force_N, m, r, c);
  if (s.status != ContactStatus::Ok) return s;
  s.point_m = k.center_m + c;
  s.normal = c * (indentation_m == 0.0 ? k.inv_size : 1.0 / r);
  return s;
}

// The ellipsoid in its principal axes W (sensor frame) and semi-axes a: A = diag(1/a) W^T,
// R = 1, so f' = (W^T f) / a, m' = det(A) A^-T m = (sign det W / (a1 a2 a3)) a .* (W^T m),
// c = W (a .* c') and n ~ A^T A c = W (c' ./ a): four products by W, no inverse. An
// indentation shrinks each semi-axis by the same length.
Solved ellipsoidClosedForm(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w) {
  Solved s;
  const bool rigid = indentation_m == 0.0;  // else the semi-axes shrink: their inverses anew
  const Eigen::Vector3d a = rigid ? k.semi_axes_m : Eigen::Vector3d(k.semi_axes_m.array() - indentation_m);
  const Eigen::Vector3d ia = rigid ? k.inv_semi_axes : Eigen::Vector3d(a.cwiseInverse());
  const Eigen::Vector3d fW = k.axes.transpose() * w.force_N;
  const Eigen::Vector3d mW = k.axes.transpose() * (w.moment_Nm - k.center_m.cross(w.force_N));
  const Eigen::Vector3d fp = fW.cwiseProduct(ia);
  const Eigen::Vector3d mp = (k.axes_sign * ia[0] * ia[1] * ia[2]) * a.cwiseProduct(mW);
  Eigen::Vector3d cp;
  s.status = unitSphereContact(fp, mp, 1.0, cp);
  if (s.status != ContactStatus::Ok) return s;
  s.point_m = k.center_m + k.axes * a.cwiseProduct(cp);
  s.normal = (k.axes * cp.cwiseProduct(ia)).normalized();
  return s;
}

// Our closed form: q = K n is normal to the axis a, so a.m = (c x f).a fixes the distance of
// c from the plane (a, f_perp); |c_perp| = r and f.n < 0 fix c_perp; the two components of
// m normal to a are linear in (z, K). Written in the sensor frame about the axis point c0.
Solved cylinderClosedForm(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w) {
  Solved s;
  const Eigen::Vector3d& a = k.direction;
  const Eigen::Vector3d& f = w.force_N;
  const Eigen::Vector3d m = w.moment_Nm - k.center_m.cross(f);
  const double fa = a.dot(f);
  const Eigen::Vector3d fperp = f - fa * a;
  const double fp = fperp.norm();
  if (!(fp * fp > 1e-18 * f.squaredNorm())) {  // force along the axis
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
  const double ir = indentation_m == 0.0 ? k.inv_size : 1.0 / r;
  // K = r (e1.m - fa y) / x; with K y / r = (e1.m - fa y) y / x, one division by x.
  const double Kyr = (e1.dot(m) - fa * y) * y / x;
  const double z = (e2.dot(m) + fa * x - Kyr) / fp;
  s.status = ContactStatus::Ok;
  s.point_m = k.center_m + x * e1 + y * e2 + z * a;
  s.normal = (x * ir) * e1 + (y * ir) * e2;
  return s;
}

// Our closed form: with m~ = m - d n x f and c = d n + u (u normal to n), the components of
// m~ normal to n give u = n x m~ / (n.f); K is what is left along n. d is the plane's offset
// from the sensor origin (precomputed), less the indentation.
Solved planeClosedForm(const ContactSurface::Constants& k, double indentation_m, const SensorWrench& w) {
  Solved s;
  const Eigen::Vector3d& n = k.direction;
  const double fn = n.dot(w.force_N);
  if (!(fn < 0.0 && fn * fn > 1e-18 * w.force_N.squaredNorm())) {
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

/// One solve on the compiled surface indented by `d`, sensor frame.
detail::Solved solveIndented(const ContactSurface& cs, const SensorWrench& w, const SurfaceWrench& w_F, double d,
                             const ContactOptions& o) {
  const ContactSurface::Constants& k = cs.constants();
  const Shape& shape = cs.surface().shape;
  switch (shape.index()) {
    case 0: return ellipsoidClosedForm(k, d, w);
    case 1: return sphereClosedForm(k, d, w);
    case 2: return cylinderClosedForm(k, d, w);
    case 3: return planeClosedForm(k, d, w);
    default: break;
  }
  Superquadric q = std::get<Superquadric>(shape);
  q.semi_axes_m.array() -= d;
  detail::Solved s = detail::superquadricContact(q, k.enclosing_scale, w_F, o);
  if (s.status == ContactStatus::Ok) {  // F -> S
    s.point_m = cs.surface().rotation * s.point_m + k.center_m;
    s.normal = cs.surface().rotation * s.normal;
  }
  return s;
}

}  // namespace

ContactResult contact(const ContactSurface& surface, const SensorWrench& w, const ContactOptions& options) {
  ContactResult out;
  if (!surface.valid()) return out;  // InvalidSurface
  if (!(w.force_N.squaredNorm() >= options.min_force_N * options.min_force_N)) {
    out.status = ContactStatus::ForceBelowThreshold;
    return out;
  }
  const bool superquadric = std::holds_alternative<Superquadric>(surface.surface().shape);
  if (superquadric && !options.allow_iterative) return out;
  const SurfaceWrench w_F = superquadric ? toSurfaceFrame(surface.surface().pose(), w) : SurfaceWrench{};
  double d = 0.0;
  detail::Solved s = solveIndented(surface, w, w_F, d, options);
  const Pad& pad = surface.surface().pad;
  int iterations = s.iterations;
  if (pad.soft() && s.status == ContactStatus::Ok) {
    // Fixed point d = law^-1(-f . n(d)): the normal of the indented surface sets the normal
    // force, which sets the indentation. It contracts by about |f_t| / (k L) a step: any pad
    // stiffer than |f_t| / L (real pads are so by orders of magnitude) converges.
    bool converged = false;
    for (int step = 1; step <= detail::kMaxPadSteps && s.status == ContactStatus::Ok; ++step) {
      const double next = padIndentation(pad, -w.force_N.dot(s.normal));
      if (std::abs(next - d) <= 1e-12 * pad.thickness_m) {
        converged = true;
        break;
      }
      d = next;
      s = solveIndented(surface, w, w_F, d, options);
      iterations += 1 + s.iterations;
    }
    if (!converged && s.status == ContactStatus::Ok) s.status = ContactStatus::NoConvergence;
  }
  if (s.status != ContactStatus::Ok) {
    out.status = s.status;
    out.iterations = iterations;
    return out;
  }
  detail::finishContact(w, s, surface.constants().length_m, options, out);
  out.indentation_m = d;
  out.iterations = iterations;
  return out;
}

}  // namespace bioaware::ftsense
