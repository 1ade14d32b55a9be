// The FYD-2 stiffness and F(A) controllers, the thesis's and the improved ones.
#include "bioaware/softness/fyd2_control.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bioaware::softness {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();  // "no request": the supervisor holds
}

ThesisStiffnessController::ThesisStiffnessController(const Fyd2Model& m, double sigma_ref)
    : m_(m), sigma_ref_(sigma_ref) {}

double ThesisStiffnessController::step(const Fyd2Reading& r) {
  // A non-finite reading would make the command NaN for good: hold (the supervisor reports it).
  if (!std::isfinite(r.force) || !std::isfinite(r.stretch_measured)) return started_ ? cmd_deg_ * kDeg : kNaN;
  if (!started_) started_ = true, cmd_deg_ = r.stretch_measured / kDeg;
  const double rho_a = 2.0 * m_.lambda.at(r.stretch_measured);            // rho = 2 lambda (5.1)
  const double delta = indentationFromForce(r.force, 0.5 * rho_a);          // (5.3)
  sigma_a_ = rho_a * delta;                                                  // (5.12)
  const double e = (sigma_ref_ - sigma_a_) * 1e-3;                          // N/mm
  const double lo = m_.stretch_min / kDeg, hi = m_.stretch_max / kDeg;
  const double next = cmd_deg_ + m_.stiffness_P * e + m_.stiffness_I * (sum_ + e);
  if (next > lo && next < hi) sum_ += e;  // no integration while clamped
  cmd_deg_ = std::clamp(cmd_deg_ + m_.stiffness_P * e + m_.stiffness_I * sum_, lo, hi);
  return cmd_deg_ * kDeg;
}

ThesisFaController::ThesisFaController(const Fyd2Model& m, double xi_ref) : m_(m), xi_ref_(xi_ref) {}

double ThesisFaController::step(const Fyd2Reading& r) {
  if (!std::isfinite(r.force) || !std::isfinite(r.stretch_measured) || !std::isfinite(r.area)) {
    return started_ ? cmd_deg_ * kDeg : kNaN;  // as the stiffness loop
  }
  if (!started_) started_ = true, cmd_deg_ = r.stretch_measured / kDeg;
  area_ = r.area;  // the latest camera frame's area (the reading holds it between frames)
  // No contact (no area or no force): nothing to regulate, hold.
  if (area_ <= 0.0 || r.force < 0.05) return cmd_deg_ * kDeg;
  const double xi_a = r.force / (area_ * area_);
  const double e = (xi_ref_ - xi_a) / xi_ref_;
  const double lo = m_.stretch_min / kDeg, hi = m_.stretch_max / kDeg;
  const double next = cmd_deg_ + m_.fa_P * e + m_.fa_I * (sum_ + e);
  if (next > lo && next < hi) sum_ += e;
  cmd_deg_ = std::clamp(cmd_deg_ + m_.fa_P * e + m_.fa_I * sum_, lo, hi);
  return cmd_deg_ * kDeg;
}

void DepthEstimator::update(const Fyd2Reading& r) {
  if (!r.force_fresh) return;
  // A non-finite sample would poison the rate filter for good: skip it (the supervisor
  // reports the sensor).
  if (!std::isfinite(r.force) || !std::isfinite(r.stretch_measured) || !std::isfinite(r.t)) return;
  const double d = indentationFromForce(r.force, m_.lambda.at(r.stretch_measured));  // (5.3)
  if (last_t_ >= 0.0 && r.t > last_t_) {
    const double raw = (d - depth_) / (r.t - last_t_);
    const double a = std::min(1.0, (r.t - last_t_) / 0.02);  // 20 ms filter on the rate
    rate_ += a * (raw - rate_);
  }
  depth_ = d, last_t_ = r.t;
  hist_depth_[head_] = d, hist_t_[head_] = r.t;
  head_ = (head_ + 1) % int(hist_t_.size());
  count_ = std::min(count_ + 1, int(hist_t_.size()));
}

double DepthEstimator::depthAt(double t) const {
  if (count_ == 0) return 0.0;
  const int n = int(hist_t_.size());
  // Samples are evenly spaced: walk back from the newest (at most `count_` steps).
  int idx = (head_ - 1 + n) % n;
  for (int k = 0; k < count_ - 1 && hist_t_[idx] > t; ++k) idx = (idx - 1 + n) % n;
  return hist_depth_[idx];
}

ImprovedStiffnessController::ImprovedStiffnessController(const Fyd2Model& m, double sigma_ref, double lead,
                                                         double trim_gain)
    : m_(m), sigma_ref_(sigma_ref), lead_(lead), trim_gain_(trim_gain), est_(m) {}

double ImprovedStiffnessController::step(const Fyd2Reading& r) {
  est_.update(r);
  const double delta = est_.depth();
  const double pred = std::max(delta + est_.rate() * lead_, 1e-4);
  // Integral trim on the relative error of sigma_a = 2 lambda delta; scheduling: working in
  // log(lambda) makes the loop gain independent of the operating point.
  const double lambda_m = m_.lambda.at(r.stretch_measured);
  if (delta > m_.stiffness_eval_min_depth) {
    const double rel = (sigma_ref_ - stiffnessAt(lambda_m, delta)) / sigma_ref_;
    trim_ = std::clamp(trim_ + trim_gain_ * rel * period(), -0.2, 0.2);
  }
  const double lambda_star = sigma_ref_ / (2.0 * pred) * std::exp(trim_);  // (5.1) inverted
  return m_.lambda.inverse(lambda_star);
}

ImprovedFaController::ImprovedFaController(const Fyd2Model& m, double xi_ref, double lead, double gain)
    : m_(m), xi_ref_(xi_ref), lead_(lead), gain_(gain), kappa_(1.0), est_(m) {}

double ImprovedFaController::step(const Fyd2Reading& r) {
  est_.update(r);
  if (r.frame_ready && r.area > 0.0) {
    // Compare the frame with the model at the frame's exposure time, not now.
    const double d = est_.depthAt(r.frame_capture_t);
    const double a_mo = modelContactArea(d, m_.finger_radius, m_.half_length);
    if (a_mo > 5e-6) kappa_ += gain_ * (std::clamp(r.area / a_mo, 0.5, 10.0) - kappa_);
  }
  const double pred = std::max(est_.depth() + est_.rate() * lead_, 1e-4);
  const double a = kappa_ * modelContactArea(pred, m_.finger_radius, m_.half_length);
  const double lambda_star = xi_ref_ * a * a / (pred * pred);
  return m_.lambda.inverse(lambda_star);
}

}  // namespace bioaware::softness
