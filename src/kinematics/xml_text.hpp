// Number and attribute text shared by the URDF and MJCF writers: 17 significant digits (a
// double reads back bit for bit), XML-escaped names, and rotations as rpy or quaternions.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "bioaware/core/number_text.hpp"

namespace bioaware::kinematics::xml {

inline std::string num(double v) {
  if (v == 0) return "0";  // also turns −0 into 0
  return significant(v, 17);
}

inline std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

/// Fixed-axis roll, pitch, yaw with R = Rz(yaw) Ry(pitch) Rx(roll) (URDF's convention), exact
/// to rounding also at pitch = ±90°: yaw from the first column, then roll and pitch from
/// Rz(−yaw) R = Ry(pitch) Rx(roll), whose (1, 0) entry is then zero by construction.
inline Eigen::Vector3d rpy(const Eigen::Matrix3d& R) {
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix3d Rp = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
  const double roll = std::atan2(-Rp(1, 2), Rp(1, 1));
  const double pitch = std::atan2(-Rp(2, 0), Rp(0, 0));
  return {roll, pitch, yaw};
}

inline Eigen::Matrix3d fromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// MuJoCo's quaternion order: w x y z.
inline std::string quat(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

}  // namespace bioaware::kinematics::xml
