// Implicit functions S(r) and gradients of the known surfaces, in their own frames.
#include "bioaware/ftsense/surface.hpp"

#include <Eigen/LU>
#include <cmath>

namespace bioaware::ftsense {
namespace {

double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

struct Evaluate {
  const Eigen::Vector3d& r;
  Eigen::Vector3d* g;

  double operator()(const Ellipsoid& e) const {  // (6.16)
    const Eigen::Vector3d Ar = e.A * r;
    if (g) *g = 2.0 * e.A.transpose() * Ar;
    return Ar.squaredNorm() - e.R_m * e.R_m;
  }
  double operator()(const Sphere& s) const {
    if (g) *g = 2.0 * r;
    return r.squaredNorm() - s.radius_m * s.radius_m;
  }
  double operator()(const Cylinder& c) const {
    const Eigen::Vector3d perp = r - c.axis.dot(r) * c.axis;
    if (g) *g = 2.0 * perp;
    return perp.squaredNorm() - c.radius_m * c.radius_m;
  }
  double operator()(const Plane& p) const {
    if (g) *g = p.normal;
    return p.normal.dot(r) - p.offset_m;
  }
  double operator()(const Superquadric& q) const {
    const double x = std::abs(r.x() / q.semi_axes_m.x()), y = std::abs(r.y() / q.semi_axes_m.y()),
                 z = std::abs(r.z() / q.semi_axes_m.z());
    const double px = std::pow(x, 2.0 / q.e2), py = std::pow(y, 2.0 / q.e2);
    const double u = px + py;
    const double F = std::pow(u, q.e2 / q.e1) + std::pow(z, 2.0 / q.e1);
    if (g) {
      // dF/dx = (2/e1) u^(e2/e1 - 1) |x/a1|^(2/e2 - 1) sign(x) / a1, and so on.
      const double common = u > 0.0 ? (2.0 / q.e1) * std::pow(u, q.e2 / q.e1 - 1.0) : 0.0;
      (*g)[0] = x > 0.0 ? common * std::pow(x, 2.0 / q.e2 - 1.0) * sgn(r.x()) / q.semi_axes_m.x() : 0.0;
      (*g)[1] = y > 0.0 ? common * std::pow(y, 2.0 / q.e2 - 1.0) * sgn(r.y()) / q.semi_axes_m.y() : 0.0;
      (*g)[2] = z > 0.0 ? (2.0 / q.e1) * std::pow(z, 2.0 / q.e1 - 1.0) * sgn(r.z()) / q.semi_axes_m.z() : 0.0;
    }
    return F - 1.0;
  }
};

struct Length {
  double operator()(const Ellipsoid& e) const {
    // The largest semi-axis: R / smallest singular value of A (estimated by the norm of A^-1).
    const double n = e.A.inverse().norm();
    return std::isfinite(n) ? e.R_m * n : e.R_m;
  }
  double operator()(const Sphere& s) const { return s.radius_m; }
  double operator()(const Cylinder& c) const { return c.radius_m; }
  double operator()(const Plane& p) const { return std::max(std::abs(p.offset_m), 0.01); }
  double operator()(const Superquadric& q) const { return q.semi_axes_m.norm(); }
};

struct Name {
  const char* operator()(const Ellipsoid&) const { return "ellipsoid"; }
  const char* operator()(const Sphere&) const { return "sphere"; }
  const char* operator()(const Cylinder&) const { return "cylinder"; }
  const char* operator()(const Plane&) const { return "plane"; }
  const char* operator()(const Superquadric&) const { return "superquadric"; }
};

}  // namespace

double surfaceFunction(const Shape& shape, const Eigen::Vector3d& r_F, Eigen::Vector3d* gradient) {
  return std::visit(Evaluate{r_F, gradient}, shape);
}

double characteristicLength(const Shape& shape) { return std::visit(Length{}, shape); }

const char* shapeName(const Shape& shape) { return std::visit(Name{}, shape); }

}  // namespace bioaware::ftsense
