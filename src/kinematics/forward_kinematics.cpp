// Forward kinematics and geometric Jacobians of DH finger chains (ch. 1.3).
#include "bioaware/kinematics/forward_kinematics.hpp"

#include <cmath>

#include "bioaware/core/error.hpp"

namespace bioaware::kinematics {

Eigen::Matrix4d Frame::matrix() const {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = p;
  return T;
}

FingerData::FingerData(const Finger& finger)
    : J(6, finger.joints()), J_sigma(6, finger.dofs()) {
  J.setZero();
  J_sigma.setZero();
  for (int i = 0; i < finger.joints(); ++i) {
    sin_alpha[static_cast<std::size_t>(i)] = std::sin(finger.dh[static_cast<std::size_t>(i)].alpha_rad);
    cos_alpha[static_cast<std::size_t>(i)] = std::cos(finger.dh[static_cast<std::size_t>(i)].alpha_rad);
  }
}

HandData::HandData(const HandModel& model) {
  fingers.reserve(model.fingers.size());
  for (const auto& f : model.fingers) fingers.emplace_back(f);
}

void fingerForwardKinematics(const Finger& finger, FingerData& data,
                             const Eigen::Ref<const Eigen::VectorXd>& q) {
  const int n = finger.joints();
  eigen_assert(q.size() == n);
  data.frames[0].R = finger.X_PB.linear();
  data.frames[0].p = finger.X_PB.translation();
  for (int i = 0; i < n; ++i) {
    const DhRow& row = finger.dh[static_cast<std::size_t>(i)];
    double st, ct;
    ::sincos(row.theta_offset_rad + q[i], &st, &ct);
    const double sa = data.sin_alpha[static_cast<std::size_t>(i)];
    const double ca = data.cos_alpha[static_cast<std::size_t>(i)];
    // Rz(θ) Tz(d) Tx(a) Rx(α): rotation columns and origin, composed onto the parent.
    Eigen::Matrix3d Ri;
    Ri << ct, -st * ca, st * sa,
          st, ct * ca, -ct * sa,
          0.0, sa, ca;
    const Eigen::Vector3d pi(row.a_m * ct, row.a_m * st, row.d_m);
    const Frame& parent = data.frames[static_cast<std::size_t>(i)];
    Frame& child = data.frames[static_cast<std::size_t>(i) + 1];
    child.p.noalias() = parent.p + parent.R * pi;
    child.R.noalias() = parent.R * Ri;
  }
}

void fingerJacobian(const Finger& finger, FingerData& data) {
  const int n = finger.joints();
  const Eigen::Vector3d& tip = data.frames[static_cast<std::size_t>(n)].p;
  for (int i = 0; i < n; ++i) {
    // Joint i turns about z of frame i (the parent of link i+1 in DH numbering).
    const Frame& axis_frame = data.frames[static_cast<std::size_t>(i)];
    const Eigen::Vector3d z = axis_frame.R.col(2);
    data.J.block<3, 1>(0, i) = z.cross(tip - axis_frame.p);
    data.J.block<3, 1>(3, i) = z;
  }
  data.J_sigma.noalias() = data.J * finger.S;  // (1.23)
}

void handForwardKinematics(const HandModel& model, HandData& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (q.size() != model.nq) {
    throw InputError("q_joints", "expected " + std::to_string(model.nq) + " joint angles, got " + std::to_string(q.size()));
  }
  for (std::size_t k = 0; k < model.fingers.size(); ++k) {
    const Finger& f = model.fingers[k];
    fingerForwardKinematics(f, data.fingers[k], q.segment(f.joint_offset, f.joints()));
    fingerJacobian(f, data.fingers[k]);
  }
}

Eigen::Vector3d fingertipPosition(const Finger& finger, const Eigen::Ref<const Eigen::VectorXd>& q) {
  FingerData data(finger);
  fingerForwardKinematics(finger, data, q);
  return data.tip(finger.joints()).p;
}

}  // namespace bioaware::kinematics
