// The published peer of the contact benchmarks: the closed forms of S. Ciotti's intrinsic
// tactile sensing library (Centro Piaggio, its::IntrinsicTactileSensing), re-implemented here.
#pragma once

#include <Eigen/Core>

namespace bioaware::bench {

/// The peer's fingertip as it stores it: a surface type, its coefficients (a, b, c: ellipsoid
/// semi-axes; a = b = c the sphere radius; a = b the cylinder radius about z; a the plane
/// z = a), the rotation R_sb taking sensor coordinates into the fingertip frame and the
/// fingertip's displacement d (sensor frame). Its solve, as published:
/// f_b = R_sb f, m_b = R_sb (m + f x d), then the surface's closed form in the fingertip frame
/// for the point c and the scale K of m = c x f + K grad S(c) (the unnormalised gradient),
/// stored in the object; K = 0 falls back to the wrench axis. Units SI here.
struct ItsClosedForm {
  enum Type { Plane, Sphere, Cylinder, Ellipsoid } type = Sphere;
  Eigen::Vector3d coeff = Eigen::Vector3d::Ones();
  Eigen::Matrix3d R_sb = Eigen::Matrix3d::Identity();
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  Eigen::Vector3d f, m, c;  ///< the last solve's wrench (fingertip frame) and point
  double K = 0.0;

  /// Compiled in its own translation unit (ftsense_its_peer.cpp), as the peer's library is:
  /// a call, not code inlined into the benchmark loop.
  int solve(const Eigen::Vector3d& f_in, const Eigen::Vector3d& m_in, double threshold);

 private:
  int wrenchAxis(const Eigen::Vector3d& p, const Eigen::Vector3d& t);
};

}  // namespace bioaware::bench
