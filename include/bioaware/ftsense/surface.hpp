// The known surfaces a contact can lie on (ellipsoid, sphere, cylinder, plane, superquadric),
// each in its own frame F placed in the sensor frame S by the pose X_SF.
#pragma once

#include <Eigen/Core>
#include <variant>

namespace bioaware::ftsense {

/// Pose X_SF of a surface frame F in the sensor frame S: p_S = R_SF p_F + p_SF.
struct Pose {
  Eigen::Matrix3d R_SF = Eigen::Matrix3d::Identity();  ///< rotation (orthonormal, det +1)
  Eigen::Vector3d p_SF = Eigen::Vector3d::Zero();      ///< origin of F in S, m
};

/// (6.16) r^T A^T A r - R^2 = 0 in F; A any invertible 3x3 (rotated, anisotropic).
struct Ellipsoid {
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();  ///< dimensionless shape matrix
  double R_m = 1.0;
};
/// |r| = radius in F (centre at the origin of F).
struct Sphere {
  double radius_m = 1.0;
};
/// Infinite circular cylinder |r - (a.r) a| = radius, axis a (unit) through the origin of F.
struct Cylinder {
  double radius_m = 1.0;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit
};
/// Plane n.r = d in F, outward normal n (unit): contact presses against -n.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, outward
  double offset_m = 0.0;                              ///< d
};
/// Barr's superquadric ((|x/a1|^(2/e2) + |y/a2|^(2/e2))^(e2/e1) + |z/a3|^(2/e1)) - 1 = 0.
/// e1 = e2 = 1 is the ellipsoid of semi-axes a1, a2, a3; e < 1 tends to a box.
struct Superquadric {
  Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Ones();  ///< a1, a2, a3
  double e1 = 1.0, e2 = 1.0;                    ///< shape exponents, in (0, 2)
};

using Shape = std::variant<Ellipsoid, Sphere, Cylinder, Plane, Superquadric>;

/// A shape placed in the sensor frame.
struct Surface {
  Shape shape;
  Pose X_SF;
};

/// S(r) of the shape in its own frame F and, when `gradient` is not null, dS/dr.
/// S < 0 inside, S > 0 outside; the gradient points outwards.
double surfaceFunction(const Shape& shape, const Eigen::Vector3d& r_F, Eigen::Vector3d* gradient);

/// Radius of a ball about the origin of F that holds the surface (planes and cylinders
/// are unbounded: returns a `scale` instead, the length that sets the solver's units).
double characteristicLength(const Shape& shape);

/// Human name of the shape type ("ellipsoid", ...), as in the JSON SPEC.
const char* shapeName(const Shape& shape);

}  // namespace bioaware::ftsense
