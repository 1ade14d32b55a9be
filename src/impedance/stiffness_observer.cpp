// Stiffness observer updates: (3.28) discrete gradient law and RLS with forgetting.
#include "bioaware/impedance/stiffness_observer.hpp"

#include <cmath>

namespace bioaware::impedance {

StiffnessObserver::StiffnessObserver(const StiffnessObserverConfig& c) : config_(c) {
  theta_ = Eigen::Vector3d(c.initial_Nm_per_rad, 0.0, 0.0);
  // Only the regressors in use get a covariance; the others stay exactly zero.
  P_ = Eigen::Matrix3d::Zero();
  P_(0, 0) = c.p0;
  if (c.regressors >= 2) P_(2, 2) = c.p0;
  if (c.regressors >= 3) P_(1, 1) = c.p0;
}

Eigen::Vector3d StiffnessObserver::regressor(double dq, double dth1, double dth2) const noexcept {
  Eigen::Vector3d phi(dq - dth1, 0.0, 0.0);
  if (config_.regressors >= 3) phi[1] = dth1;
  if (config_.regressors >= 2) phi[2] = dth2;
  return phi;
}

double StiffnessObserver::predictedSigmaRate(double dq, double dth1, double dth2) const noexcept {
  if (config_.law == StiffnessLaw::Gradient) return theta_[0] * (dq - dth1);
  return regressor(dq, dth1, dth2).dot(theta_);
}

bool StiffnessObserver::step(double sigma_rate, double dq, double dth1, double dth2, double T) noexcept {
  if (!std::isfinite(sigma_rate) || !std::isfinite(dq) || !std::isfinite(dth1) || !std::isfinite(dth2) ||
      !std::isfinite(T)) {
    return false;
  }
  if (config_.law == StiffnessLaw::Gradient) {
    // (3.28): K(k+1) = K(k) + T alpha Sigma-residual sgn(q^D - th1^D)
    const double next = theta_[0] + T * stiffnessObserverRate(config_.alpha, theta_[0], sigma_rate, dq - dth1);
    if (!std::isfinite(next)) return false;
    theta_[0] = next;
    return true;
  }
  const Eigen::Vector3d phi = regressor(dq, dth1, dth2);
  const Eigen::Vector3d Pphi = P_ * phi;
  const double denom = config_.forgetting + phi.dot(Pphi);
  const Eigen::Vector3d gain = Pphi / denom;
  const Eigen::Vector3d theta = theta_ + gain * (sigma_rate - phi.dot(theta_));
  Eigen::Matrix3d P = (P_ - gain * Pphi.transpose()) / config_.forgetting;
  P = 0.5 * (P + P.transpose());
  // Covariance ceiling: no wind-up while the deflection does not move.
  const double tr = P.trace();
  const double ceiling = config_.regressors * config_.p0;
  if (tr > ceiling) P *= ceiling / tr;
  if (!theta.allFinite() || !P.allFinite()) return false;
  theta_ = theta;
  P_ = P;
  return true;
}

}  // namespace bioaware::impedance
