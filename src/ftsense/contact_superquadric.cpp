// Contact on a superquadric by Newton's method on (6.14)-(6.15) and S(c) = 0 with the analytic
// Hessian of S, started at the closed form of the ellipsoid that encloses the superquadric.
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "contact_detail.hpp"

namespace bioaware::ftsense::detail {
namespace {

using SqVec4 = Eigen::Matrix<double, 4, 1>;
using SqMat4 = Eigen::Matrix<double, 4, 4>;

/// S, its gradient g and Hessian H at r (frame F). With X = |x|/a1, P = X^(2/e2),
/// u = Px + Py: S = u^(e2/e1) + Z^(2/e1) - 1. False where a power is not finite (on an axis
/// of a pinched shape, whose Hessian is unbounded there).
bool superquadricDerivatives(const Superquadric& q, const Eigen::Vector3d& r, double& S, Eigen::Vector3d& g,
                             Eigen::Matrix3d& H) {
  const double p = 2.0 / q.e2, e = q.e2 / q.e1, rz = 2.0 / q.e1;
  const Eigen::Vector3d& a = q.semi_axes_m;
  double P[2], dP[2], d2P[2];
  for (int i = 0; i < 2; ++i) {
    const double X = std::abs(r[i]) / a[i], sign = r[i] < 0.0 ? -1.0 : 1.0;
    P[i] = std::pow(X, p);
    dP[i] = X > 0.0 ? p * (P[i] / X) * sign / a[i] : 0.0;                        // dP/dx
    d2P[i] = X > 0.0 ? p * (p - 1.0) * (P[i] / (X * X)) / (a[i] * a[i]) : 0.0;  // d2P/dx2
  }
  const double u = P[0] + P[1];
  const double ue = std::pow(u, e);
  const double u1 = u > 0.0 ? e * ue / u : 0.0, u2 = u > 0.0 ? e * (e - 1.0) * ue / (u * u) : 0.0;
  const double Z = std::abs(r[2]) / a[2], zsign = r[2] < 0.0 ? -1.0 : 1.0;
  const double Zr = std::pow(Z, rz);
  S = ue + Zr - 1.0;
  g << u1 * dP[0], u1 * dP[1], Z > 0.0 ? rz * (Zr / Z) * zsign / a[2] : 0.0;
  H.setZero();
  H(0, 0) = u2 * dP[0] * dP[0] + u1 * d2P[0];
  H(1, 1) = u2 * dP[1] * dP[1] + u1 * d2P[1];
  H(0, 1) = H(1, 0) = u2 * dP[0] * dP[1];
  H(2, 2) = Z > 0.0 ? rz * (rz - 1.0) * (Zr / (Z * Z)) / (a[2] * a[2]) : 0.0;
  return std::isfinite(S) && g.allFinite() && H.allFinite();
}

/// Scaled unknowns x = c / L and nu = lambda / (|f| L^2), where m = c x f + lambda grad S:
/// R1 = x x f^ + nu L g - m / (|f| L), R2 = S; both dimensionless, O(1) at the solution's scale.
struct SqNewton {
  const Superquadric& q;
  Eigen::Vector3d fhat, mhat;  ///< f / |f|, m / (|f| L)
  double L;

  bool evaluate(const SqVec4& x, SqVec4& R, SqMat4* J, Eigen::Vector3d* gOut) const {
    double S;
    Eigen::Vector3d g;
    Eigen::Matrix3d H;
    if (!superquadricDerivatives(q, L * x.head<3>(), S, g, H)) return false;
    R.head<3>() = x.head<3>().cross(fhat) + x[3] * L * g - mhat;
    R[3] = S;
    if (J) {
      Eigen::Matrix3d fx;  // d(x x f^)/dx = -[f^]x
      fx << 0.0, fhat.z(), -fhat.y(), -fhat.z(), 0.0, fhat.x(), fhat.y(), -fhat.x(), 0.0;
      J->topLeftCorner<3, 3>() = fx + (x[3] * L * L) * H;
      J->block<3, 1>(0, 3) = L * g;
      J->block<1, 3>(3, 0) = L * g.transpose();
      (*J)(3, 3) = 0.0;
    }
    if (gOut) *gOut = g;
    return R.allFinite();
  }
};

}  // namespace

double enclosingScale(const Superquadric& q) {
  // In normalised coordinates Barr's parametrisation gives |c|^2 = cos^(2 e1)(eta) g(omega) +
  // sin^(2 e1)(eta), g = cos^(2 e2) + sin^(2 e2), whose largest value G over omega is
  // max(1, 2^(1 - e2)). With x = cos^2(eta), G x^e1 + (1 - x)^e1 peaks at an end (G) for
  // e1 >= 1 and, for e1 < 1, where (x / (1 - x))^(1 - e1) = G: there it is (1 + rho)^(1 - e1)
  // with rho = G^(1 / (1 - e1)). The square root is the largest |c|: the exact enclosing scale.
  const double G = std::max(1.0, std::pow(2.0, 1.0 - q.e2));
  if (q.e1 >= 1.0) return std::sqrt(G);
  const double rho = std::pow(G, 1.0 / (1.0 - q.e1));
  return std::sqrt(std::pow(1.0 + rho, 1.0 - q.e1));
}

Solved superquadricContact(const Superquadric& q, double enclosing_scale, const SurfaceWrench& w,
                           const ContactOptions& o) {
  Solved out;
  const Eigen::Vector3d& f = w.force_N;
  const double fnorm = f.norm();
  const double L = q.semi_axes_m.norm();
  // The warm start: the closed form on the enclosing ellipsoid (semi-axes s a, frame F).
  const Eigen::Vector3d a = enclosing_scale * q.semi_axes_m;
  Eigen::Vector3d cp;
  const ContactStatus start = unitSphereContact(f.cwiseQuotient(a), a.cwiseProduct(w.moment_Nm) / (a[0] * a[1] * a[2]),
                                                1.0, cp);
  if (start == ContactStatus::AxisMissesSurface) {
    // K = 0 and the axis misses the enclosing ellipsoid: it misses the superquadric inside it.
    out.status = start;
    return out;
  }
  if (start == ContactStatus::Ok) {
    const SqNewton problem{q, f / fnorm, w.moment_Nm / (fnorm * L), L};
    const Eigen::Vector3d c0 = a.cwiseProduct(cp);
    SqVec4 x;
    x.head<3>() = c0 / L;
    // nu from the moment left at the start, projected on the superquadric's gradient there.
    x[3] = 0.0;
    SqVec4 R, step;
    SqMat4 J;
    Eigen::Vector3d g;
    if (problem.evaluate(x, R, nullptr, &g) && g.squaredNorm() > 0.0) {
      x[3] = (problem.mhat - x.head<3>().cross(problem.fhat)).dot(g) / (L * g.squaredNorm());
    }
    bool ok = problem.evaluate(x, R, &J, &g);
    double rn = ok ? R.norm() : INFINITY;
    int it = 0;
    for (; ok && it < o.max_iterations && !(rn < o.tolerance); ++it) {
      step = J.partialPivLu().solve(-R);
      if (!step.allFinite()) {
        ok = false;
        break;
      }
      // Backtracking: halve the Newton step until the residual falls (damps the first steps
      // from the ellipsoid, which may cross an edge of a boxy shape).
      double t = 1.0;
      bool improved = false;
      SqVec4 xt, Rt;
      SqMat4 Jt;
      Eigen::Vector3d gt;
      for (int k = 0; k < 12 && !improved; ++k, t *= 0.5) {
        xt = x + t * step;
        improved = problem.evaluate(xt, Rt, &Jt, &gt) && Rt.norm() < rn;
      }
      if (!improved) break;
      x = xt;
      R = Rt;
      J = Jt;
      g = gt;
      rn = R.norm();
    }
    if (ok && rn < std::max(o.tolerance, 1e-12) && f.dot(g) < 0.0) {
      out.status = ContactStatus::Ok;
      out.point_m = L * x.head<3>();
      out.normal = g.normalized();
      out.iterations = it;
      return out;
    }
    out.iterations = it;
  }
  // Newton did not get there (a start on the far side of an edge, a pinched axis): the
  // Levenberg–Marquardt solve from the wrench axis, which tries every entry point.
  const ContactResult r = contactIterative(q, w, o);
  out.status = r.status;
  out.iterations += r.iterations;
  if (r.contact()) {
    out.point_m = r.point_m;
    out.normal = r.normal;
  }
  return out;
}

}  // namespace bioaware::ftsense::detail
