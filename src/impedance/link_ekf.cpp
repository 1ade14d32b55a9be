// EKF on (3.25)-(3.27), Joseph-form covariance update, P repaired if it loses definiteness.
#include "bioaware/impedance/link_ekf.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace bioaware::impedance {

const char* toString(EkfStatus s) {
  switch (s) {
    case EkfStatus::Ok: return "ok";
    case EkfStatus::NonFiniteInput: return "non_finite_input";
    case EkfStatus::CovarianceRepaired: return "covariance_repaired";
  }
  return "unknown";
}

LinkEkf::LinkEkf(const LinkEkfConfig& config, double T) : config_(config), T_(T), x_(config.x0), P_(config.P0) {}

Eigen::Vector4d LinkEkf::transition(const Eigen::Vector4d& x, double u, double T, EkfDiscreteModel model) noexcept {
  Eigen::Vector4d n;
  const double a = x[2] * u - x[3] * x[1];  // q'' = u/I - (N/I) q'
  const double half_T2 = model == EkfDiscreteModel::Corrected ? 0.5 * T * T : 0.0;  // (3.27) has none
  n[0] = x[0] + T * x[1] + half_T2 * a;
  n[1] = x[1] + T * a;
  n[2] = x[2];
  n[3] = x[3];
  return n;
}

Eigen::Matrix4d LinkEkf::transitionJacobian(const Eigen::Vector4d& x, double u, double T,
                                            EkfDiscreteModel model) noexcept {
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  const double half_T2 = model == EkfDiscreteModel::Corrected ? 0.5 * T * T : 0.0;
  // d a / d x = [0, -x4, u, -x2]
  F(0, 1) = T - half_T2 * x[3];
  F(0, 2) = half_T2 * u;
  F(0, 3) = -half_T2 * x[1];
  F(1, 1) = 1.0 - T * x[3];
  F(1, 2) = T * u;
  F(1, 3) = -T * x[1];
  return F;
}

EkfStatus LinkEkf::step(double u, double q, double dq) noexcept {
  if (!std::isfinite(u) || !std::isfinite(q) || !std::isfinite(dq)) return EkfStatus::NonFiniteInput;
  Eigen::Vector4d x = x_;
  Eigen::Matrix4d P = P_;
  if (has_previous_input_) {
    // Corrected: the input averaged over the interval (trapezoidal), since holding u_(k-1)
    // delays the acceleration by T/2, which reads as a damping bias of I w^2 T / 2.
    // Printed (3.27): u_(k-1) held.
    const EkfDiscreteModel model = config_.model;
    const double u_pred = model == EkfDiscreteModel::Corrected ? 0.5 * (u_previous_ + u) : u_previous_;
    const Eigen::Matrix4d F = transitionJacobian(x, u_pred, T_, model);
    x = transition(x, u_pred, T_, model);
    P = F * P * F.transpose() + config_.Q;
  }
  // Correction with y = H x, H = [I2 0].
  const Eigen::Matrix2d S = P.topLeftCorner<2, 2>() + config_.R;
  const Eigen::Matrix<double, 4, 2> K = P.leftCols<2>() * S.inverse();
  const Eigen::Vector2d innovation(q - x[0], dq - x[1]);
  x += K * innovation;
  Eigen::Matrix4d IKH = Eigen::Matrix4d::Identity();
  IKH.leftCols<2>() -= K;
  P = IKH * P * IKH.transpose() + K * config_.R * K.transpose();  // Joseph form
  P = 0.5 * (P + P.transpose());
  P.triangularView<Eigen::StrictlyUpper>() = P.transpose();  // exactly symmetric
  if (!x.allFinite() || !P.allFinite()) return EkfStatus::NonFiniteInput;
  EkfStatus status = EkfStatus::Ok;
  Eigen::LLT<Eigen::Matrix4d> llt(P);
  if (llt.info() != Eigen::Success) {
    // Lost definiteness to round-off: lift the spectrum above a small floor.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(P);
    const double floor = 1e-12 * std::max(1.0, eig.eigenvalues().cwiseAbs().maxCoeff());
    const Eigen::Vector4d lam = eig.eigenvalues().cwiseMax(floor);
    P = eig.eigenvectors() * lam.asDiagonal() * eig.eigenvectors().transpose();
    P.triangularView<Eigen::StrictlyUpper>() = P.transpose();
    status = EkfStatus::CovarianceRepaired;
  }
  // 1/I > 0 once it has been estimated (a physical bound; see the header).
  x3_max_ = std::max(x3_max_, x[2]);
  if (x3_max_ > 0.0 && x[2] < 1e-3 * x3_max_) x[2] = 1e-3 * x3_max_;
  x_ = x;
  P_ = P;
  u_previous_ = u;
  has_previous_input_ = true;
  return status;
}

double LinkEkf::inertia() const noexcept {
  return x_[2] > 0.0 ? 1.0 / x_[2] : std::numeric_limits<double>::quiet_NaN();
}

double LinkEkf::damping() const noexcept {
  return x_[2] > 0.0 ? x_[3] / x_[2] : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace bioaware::impedance
