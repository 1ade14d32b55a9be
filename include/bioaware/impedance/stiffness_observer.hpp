// The stiffness observer of section 3.4.1: the gradient law (3.16), continuous and discrete
// (3.28), and the recursive-least-squares law of the `improved` configuration.
#pragma once

#include <Eigen/Core>

namespace bioaware::impedance {

enum class StiffnessLaw {
  Gradient,               ///< (3.16)/(3.28): K' = alpha (Sigma' - K (q' - th1')) sgn(q' - th1')
  RecursiveLeastSquares,  ///< Sigma' = K (q' - th1') + c1 th1' + c2 th2', exponential forgetting
};

struct StiffnessObserverConfig {
  StiffnessLaw law = StiffnessLaw::Gradient;
  double alpha = 2000.0;          ///< gain of (3.16), 1/(rad)
  double initial_Nm_per_rad = 0.0;
  double forgetting = 0.995;      ///< RLS forgetting factor lambda in (0, 1]
  double p0 = 1e4;                ///< RLS initial covariance (and its ceiling)
  int regressors = 3;             ///< RLS: 1 = (q'-th1'), 2 = + th2', 3 = + th1' and th2'
};

/// sgn of (3.17).
inline double sgn(double x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

/// (3.16) with the residual of (3.14)-(3.15): the rate of the stiffness estimate, N m/(rad s).
/// sigma_rate: measured rate of the elastic torque; deflection_rate: q' - th1'.
inline double stiffnessObserverRate(double alpha, double K_hat, double sigma_rate, double deflection_rate) noexcept {
  return alpha * (sigma_rate - K_hat * deflection_rate) * sgn(deflection_rate);
}

/// Discrete observer; a step allocates nothing and never throws.
class StiffnessObserver {
 public:
  explicit StiffnessObserver(const StiffnessObserverConfig& config);
  /// One update with the measured elastic-torque rate (N m/s) and the angle rates (rad/s).
  /// Returns false (state unchanged) when an input is not finite.
  bool step(double sigma_rate, double dq, double dtheta1, double dtheta2, double T) noexcept;
  double stiffness() const noexcept { return theta_[0]; }
  /// The model's prediction of Sigma' (used by the combined observer to rebuild Sigma).
  double predictedSigmaRate(double dq, double dtheta1, double dtheta2) const noexcept;

 private:
  Eigen::Vector3d regressor(double dq, double dtheta1, double dtheta2) const noexcept;
  StiffnessObserverConfig config_;
  Eigen::Vector3d theta_;  ///< [K, c1, c2]
  Eigen::Matrix3d P_;
};

}  // namespace bioaware::impedance
