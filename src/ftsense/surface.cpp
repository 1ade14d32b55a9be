// Implicit functions S(r) and gradients of the known surfaces, in their own frames; their
// construction from semi-axes, their checks, and their offsets under a compressed pad.
#include "bioaware/ftsense/surface.hpp"

#include <Eigen/LU>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "bioaware/core/error.hpp"

namespace bioaware::ftsense {
namespace {

double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

struct Evaluate {
  const Eigen::Vector3d& r;
  Eigen::Vector3d* g;

  double operator()(const Ellipsoid& e) const {  // (6.16)
    const Eigen::Vector3d Ar = e.A * r;
    if (g) *g = 2.0 * e.A.transpose() * Ar;
    return Ar.squaredNorm() - e.R * e.R;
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
    return std::isfinite(n) ? e.R * n : e.R;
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

void ellipsoidAxes(const Ellipsoid& e, Eigen::Vector3d& semi_axes_m, Eigen::Matrix3d& axes) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(e.A.transpose() * e.A);
  semi_axes_m = e.R * es.eigenvalues().cwiseSqrt().cwiseInverse();
  axes = es.eigenvectors();
}

Ellipsoid Ellipsoid::fromSemiAxes(const Eigen::Vector3d& semi_axes_m, const Eigen::Matrix3d& axes) {
  Ellipsoid e;
  e.A = semi_axes_m.cwiseInverse().asDiagonal() * axes.transpose();
  e.R = 1.0;
  return e;
}

Surface Surface::sphere(double radius_m, const Eigen::Vector3d& center_m) {
  return Surface{Sphere{radius_m}, center_m};
}
Surface Surface::plane(const Eigen::Vector3d& normal, double offset_m) { return Surface{Plane{normal, offset_m}}; }
Surface Surface::cylinder(double radius_m, const Eigen::Vector3d& axis) { return Surface{Cylinder{radius_m, axis}}; }
Surface Surface::ellipsoid(const Eigen::Vector3d& semi_axes_m, const Eigen::Matrix3d& axes) {
  return Surface{Ellipsoid::fromSemiAxes(semi_axes_m, axes)};
}
Surface Surface::superquadric(const Eigen::Vector3d& semi_axes_m, double e1, double e2) {
  return Surface{Superquadric{semi_axes_m, e1, e2}};
}

namespace {

double checkedPositive(double v, const std::string& field) {
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError(field, "must be > 0 and finite, got " + showValue(v));
  return v;
}

Eigen::Vector3d checkedDirection(const Eigen::Vector3d& v, const std::string& field) {
  if (!v.allFinite() || !(v.norm() > 1e-12)) throw InputError(field, "must be a finite non-zero vector");
  return v.normalized();
}

double smallestSemiAxis(const Ellipsoid& e) {
  Eigen::Vector3d a;
  Eigen::Matrix3d V;
  ellipsoidAxes(e, a, V);
  return a.minCoeff();
}

}  // namespace

const Eigen::Vector3d& checkedSemiAxes(const Eigen::Vector3d& a, const std::string& field) {
  for (int i = 0; i < 3; ++i) checkedPositive(a[i], field + "[" + std::to_string(i) + "]");
  return a;
}

void checkSurface(Surface& s, const std::string& path) {
  double smallest = INFINITY;  // the size a pad must stay thinner than
  if (auto* e = std::get_if<Ellipsoid>(&s.shape)) {
    const double scale = e->A.cwiseAbs().maxCoeff();
    if (!e->A.allFinite() || !(std::abs(e->A.determinant()) > 1e-12 * scale * scale * scale)) {
      throw InputError(path + ".A", "must be invertible (det = " + showValue(e->A.determinant()) + ")");
    }
    checkedPositive(e->R, path + ".R");
    smallest = smallestSemiAxis(*e);
  } else if (auto* sp = std::get_if<Sphere>(&s.shape)) {
    smallest = checkedPositive(sp->radius_m, path + ".radius_m");
  } else if (auto* c = std::get_if<Cylinder>(&s.shape)) {
    smallest = checkedPositive(c->radius_m, path + ".radius_m");
    c->axis = checkedDirection(c->axis, path + ".axis");
  } else if (auto* p = std::get_if<Plane>(&s.shape)) {
    p->normal = checkedDirection(p->normal, path + ".normal");
    if (!std::isfinite(p->offset_m)) throw InputError(path + ".offset_m", "must be finite, got " + showValue(p->offset_m));
  } else if (auto* q = std::get_if<Superquadric>(&s.shape)) {
    checkedSemiAxes(q->semi_axes_m, path + ".semi_axes_m");
    smallest = q->semi_axes_m.minCoeff();
    for (const auto& [key, v] : {std::pair{"e1", q->e1}, std::pair{"e2", q->e2}}) {
      if (!(v > 0.0 && v < 2.0)) throw InputError(path + "." + key, "must be in (0, 2), got " + showValue(v));
    }
  }
  if (!s.center_m.allFinite()) throw InputError(path + ".center_m", "must be finite");
  const Eigen::Matrix3d& R = s.rotation;
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      R.determinant() < 0.0) {
    throw InputError(path + ".rotation", "must be a rotation matrix (orthonormal, det +1)");
  }
  checkPad(s.pad, path + ".pad");
  if (s.pad.soft() && !(s.pad.thickness_m < smallest)) {
    throw InputError(path + ".pad.thickness_m", "must be smaller than the surface's smallest radius or semi-axis (" +
                                                    showValue(smallest) + " m), got " + showValue(s.pad.thickness_m));
  }
}

Shape indentedShape(const Shape& shape, double d) {
  return std::visit(
      [d](const auto& s) -> Shape {
        using T = std::decay_t<decltype(s)>;
        T out = s;
        if constexpr (std::is_same_v<T, Sphere> || std::is_same_v<T, Cylinder>) {
          out.radius_m -= d;
        } else if constexpr (std::is_same_v<T, Plane>) {
          out.offset_m -= d;
        } else if constexpr (std::is_same_v<T, Superquadric>) {
          out.semi_axes_m.array() -= d;
        } else {  // each principal semi-axis less d
          Eigen::Vector3d a;
          Eigen::Matrix3d V;
          ellipsoidAxes(s, a, V);
          return Ellipsoid::fromSemiAxes(a.array() - d, V);
        }
        return out;
      },
      shape);
}

}  // namespace bioaware::ftsense
