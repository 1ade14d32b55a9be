// FYD-2 controllers (thesis ch. 5.3.2-5.3.3, fig. 5.6): the thesis's PI loops for constant
// stiffness and for F(A) = xi A^2 tracking, and improved ones (feed-forward from the
// characterization and the contact model, latency-compensated camera feedback, 1 kHz).
#pragma once

#include <array>

#include "bioaware/softness/fyd2_device.hpp"
#include "bioaware/softness/fyd2_model.hpp"

namespace bioaware::softness {

/// A controller runs every `period()` seconds on the latest reading and returns the stretch
/// angle command theta_s [rad]. Steps never allocate nor throw. Controllers keep a reference
/// to the model, which must outlive them.
class Fyd2Controller {
 public:
  virtual ~Fyd2Controller() = default;
  virtual double step(const Fyd2Reading& r) = 0;
  virtual double period() const = 0;
};

/// The thesis's constant-stiffness loop (fig. 5.6a): rho_a from the characterization at the
/// measured motor position, delta from (5.3), sigma_a = rho_a delta (5.12), and a PI on
/// sigma_r - sigma_a in N/mm that moves the motors. Reading of the thesis (which gives only
/// P = 1, I = 0.01): each step moves the position command by P e + I sum(e) degrees (the
/// PI acts on the motor position increment), at `thesis_rate_hz`.
class ThesisStiffnessController : public Fyd2Controller {
 public:
  ThesisStiffnessController(const Fyd2Model& m, double sigma_ref_N_per_m);
  double step(const Fyd2Reading& r) override;
  double period() const override { return 1.0 / m_.thesis_rate; }
  double sigmaActual() const { return sigma_a_; }  ///< N/m

 private:
  const Fyd2Model& m_;
  double sigma_ref_, sum_ = 0.0, cmd_deg_ = 0.0, sigma_a_ = 0.0;
  bool started_ = false;
};

/// The thesis's F(A) loop (fig. 5.6b): xi_a = F / A_m^2 from the load cell and the latest
/// camera area, PI on xi_r - xi_a (relative error: the thesis's gains P = 5, I = 0.3 act on
/// a coefficient of order 1e-5 N/mm^4 otherwise and would do nothing), same increment form.
class ThesisFaController : public Fyd2Controller {
 public:
  ThesisFaController(const Fyd2Model& m, double xi_ref_N_per_m4);
  double step(const Fyd2Reading& r) override;
  double period() const override { return 1.0 / m_.thesis_rate; }

 private:
  const Fyd2Model& m_;
  double xi_ref_, sum_ = 0.0, cmd_deg_ = 0.0, area_ = 0.0;
  bool started_ = false;
};

/// Depth estimate shared by the improved controllers: (5.3) at every load-cell sample, its
/// rate from a first-order filtered difference, and a 1 s history for latency compensation.
class DepthEstimator {
 public:
  explicit DepthEstimator(const Fyd2Model& m) : m_(m) {}
  void update(const Fyd2Reading& r);
  double depth() const { return depth_; }
  double rate() const { return rate_; }
  /// Depth estimated at time `t` (nearest stored sample; the newest when t is in the future).
  double depthAt(double t) const;

 private:
  const Fyd2Model& m_;
  double depth_ = 0.0, rate_ = 0.0, last_t_ = -1.0;
  std::array<double, 1024> hist_depth_{}, hist_t_{};
  int head_ = 0, count_ = 0;
};

/// Improved constant stiffness: feed-forward theta_s = lambda^-1(sigma_r / (2 delta_pred))
/// with delta predicted `lead` seconds ahead (the motors' lag), and an integral trim on the
/// relative stiffness error scheduled by the characterization's local slope; 1 kHz.
class ImprovedStiffnessController : public Fyd2Controller {
 public:
  ImprovedStiffnessController(const Fyd2Model& m, double sigma_ref_N_per_m, double lead_s = 0.03,
                              double trim_gain_per_s = 2.0);
  double step(const Fyd2Reading& r) override;
  double period() const override { return 1.0 / m_.improved_rate; }

 private:
  const Fyd2Model& m_;
  double sigma_ref_, lead_, trim_gain_, trim_ = 0.0;
  DepthEstimator est_;
};

/// Improved F(A): feed-forward from the contact model, lambda* = xi_r (kappa A_mo(delta))^2 /
/// delta^2 so that lambda delta^2 = xi_r A^2, with delta predicted ahead; the area
/// correction kappa is estimated online from each camera frame against the model evaluated
/// at that frame's exposure time (latency compensation), starting from 1 (the bare model); 1 kHz.
class ImprovedFaController : public Fyd2Controller {
 public:
  ImprovedFaController(const Fyd2Model& m, double xi_ref_N_per_m4, double lead_s = 0.03, double kappa_gain = 0.3);
  double step(const Fyd2Reading& r) override;
  double period() const override { return 1.0 / m_.improved_rate; }
  double kappa() const { return kappa_; }

 private:
  const Fyd2Model& m_;
  double xi_ref_, lead_, gain_, kappa_;
  DepthEstimator est_;
};

}  // namespace bioaware::softness
