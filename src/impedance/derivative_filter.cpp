// Coefficients of the backward-difference (3.30) and Savitzky-Golay derivative filters.
#include "bioaware/impedance/derivative_filter.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "bioaware/core/error.hpp"

namespace bioaware::impedance {

const char* toString(DerivativeKind kind) {
  return kind == DerivativeKind::SavitzkyGolay ? "savitzky_golay" : "backward_difference";
}

DerivativeFilter::DerivativeFilter(const DerivativeFilterConfig& c, double T) {
  if (!(T > 0.0) || !std::isfinite(T)) throw InputError("sample_time_s", "must be > 0 s and finite, got " + showValue(T));
  if (c.kind == DerivativeKind::BackwardDifference) {
    // (3.30) applied d times: x^(d) ~ sum_j (-1)^j C(d, j) x_{k-j} / T^d.
    window_ = 4;
    lag_ = 0;
    const double binom[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
    for (int d = 0; d < kOrders; ++d) {
      for (int j = 0; j <= d; ++j) coeff_[d][j] = ((j % 2) ? -1.0 : 1.0) * binom[d][j] / std::pow(T, d);
    }
    return;
  }
  if (c.degree < 3) throw InputError("derivative.degree", "a Savitzky-Golay fit needs degree >= 3 (derivatives up to the third), got " + showValue(c.degree));
  // In long arithmetic: a half window near INT_MAX must be refused, not overflow.
  const long window = 2L * c.half_window + 1;
  if (c.half_window < 0 || window > kMaxWindow) {
    throw InputError("derivative.half_window", "must be in [0, " + std::to_string((kMaxWindow - 1) / 2) +
                                                   "] (a window of at most " + std::to_string(kMaxWindow) +
                                                   " samples), got " + showValue(c.half_window));
  }
  window_ = static_cast<int>(window);
  if (window_ <= c.degree) {
    throw InputError("derivative.half_window", showValue(c.half_window) + " is too short for degree " +
                                                   showValue(c.degree) + " (needs 2 half_window + 1 > degree)");
  }
  lag_ = c.half_window;
  // Least-squares polynomial in s = (centre time - sample time)/T... written in s_j = h - j,
  // the sample x_{k-j} sits s_j samples after the centre; derivative d at s = 0 is d! a_d.
  Eigen::MatrixXd A(window_, c.degree + 1);
  for (int j = 0; j < window_; ++j) {
    const double s = c.half_window - j;
    for (int p = 0; p <= c.degree; ++p) A(j, p) = std::pow(s, p);
  }
  const Eigen::MatrixXd pinv = (A.transpose() * A).ldlt().solve(A.transpose());
  double factorial = 1.0;
  for (int d = 0; d < kOrders; ++d) {
    if (d > 0) factorial *= d;
    for (int j = 0; j < window_; ++j) coeff_[d][j] = factorial * pinv(d, j) / std::pow(T, d);
  }
}

void DerivativeFilter::push(double x) noexcept {
  head_ = (head_ + 1) % window_;
  buffer_[head_] = x;
  if (count_ < window_) ++count_;
}

double DerivativeFilter::value(int order) const noexcept {
  if (order < 0 || order >= kOrders) return 0.0;
  double v = 0.0;
  const int n = count_ < window_ ? count_ : window_;
  for (int j = 0; j < n; ++j) {
    int i = head_ - j;
    if (i < 0) i += window_;
    v += coeff_[order][j] * buffer_[i];
  }
  return v;
}

}  // namespace bioaware::impedance
