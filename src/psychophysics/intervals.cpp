// Wald (4.7), Wilson and the other common binomial intervals for a Bernoulli mean.
#include "bioaware/psychophysics/intervals.hpp"

#include <algorithm>
#include <boost/math/special_functions/beta.hpp>
#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <limits>

#include "bioaware/core/error.hpp"

namespace bioaware::psychophysics {

Interval waldInterval(std::size_t successes, std::size_t n, double z) {
  if (n == 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double N = static_cast<double>(n);
  const double m = static_cast<double>(successes) / N;  // m_n
  const double half = z * std::sqrt(m * (1.0 - m) / N);  // (4.7)
  return {std::max(0.0, m - half), std::min(1.0, m + half)};
}

Interval wilsonInterval(std::size_t successes, std::size_t n, double z) {
  if (n == 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double N = static_cast<double>(n);
  const double m = static_cast<double>(successes) / N;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / N;
  const double centre = (m + z2 / (2.0 * N)) / denom;
  const double half = z / denom * std::sqrt(m * (1.0 - m) / N + z2 / (4.0 * N * N));
  // At 0/n and n/n one bound is exactly 0 or 1; keep it exact rather than 1e-17 off.
  const double lo = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  const double hi = successes == n ? 1.0 : std::min(1.0, centre + half);
  return {lo, hi};
}

ProportionEstimate estimateProportion(std::size_t successes, std::size_t n, double z) {
  ProportionEstimate e;
  e.n = n;
  e.successes = successes;
  e.mean = n == 0 ? std::numeric_limits<double>::quiet_NaN()
                  : static_cast<double>(successes) / static_cast<double>(n);
  e.wald = waldInterval(successes, n, z);
  e.wilson = wilsonInterval(successes, n, z);
  return e;
}

namespace {

struct MethodName {
  IntervalMethod method;
  const char* name;
};
constexpr MethodName kMethods[] = {
    {IntervalMethod::wald, "wald"},
    {IntervalMethod::wald_cc, "wald-cc"},
    {IntervalMethod::wilson, "wilson"},
    {IntervalMethod::wilson_cc, "wilson-cc"},
    {IntervalMethod::agresti_coull, "agresti-coull"},
    {IntervalMethod::clopper_pearson, "clopper-pearson"},
    {IntervalMethod::jeffreys, "jeffreys"},
};

Interval clip(double lo, double hi) { return {std::clamp(lo, 0.0, 1.0), std::clamp(hi, 0.0, 1.0)}; }

/// One bound of the score interval around p_c (prop.test's form): sign -1 lower, +1 upper.
double scoreBound(double p_c, double n, double z, double sign) {
  const double z22n = z * z / (2.0 * n);
  return (p_c + z22n + sign * z * std::sqrt(p_c * (1.0 - p_c) / n + z22n / (2.0 * n))) / (1.0 + 2.0 * z22n);
}

}  // namespace

IntervalMethod parseIntervalMethod(const std::string& text, const std::string& option) {
  for (const auto& m : kMethods)
    if (text == m.name) return m.method;
  throw InputError(option, "expected wald|wald-cc|wilson|wilson-cc|agresti-coull|clopper-pearson|jeffreys, got " +
                               showValue(text));
}

std::string intervalMethodName(IntervalMethod method) {
  for (const auto& m : kMethods)
    if (m.method == method) return m.name;
  return "?";
}

double normalQuantile(double p) { return -std::sqrt(2.0) * boost::math::erfc_inv(2.0 * p); }

Interval binomialInterval(std::size_t successes, std::size_t n, double level, IntervalMethod method) {
  if (n == 0) throw InputError("trials", "must be >= 1, got 0");
  if (successes > n) {
    throw InputError("successes", "must not exceed the trials (" + std::to_string(n) + "), got " +
                                      std::to_string(successes));
  }
  if (!(level > 0.0 && level < 1.0)) throw InputError("level", "must lie in (0, 1), got " + showValue(level));
  const double N = static_cast<double>(n), k = static_cast<double>(successes);
  const double alpha = 1.0 - level;
  const double z = normalQuantile(1.0 - alpha / 2.0);
  const double m = k / N;
  switch (method) {
    case IntervalMethod::wald:
    case IntervalMethod::wald_cc: {
      const double err = z * std::sqrt(m * (1.0 - m) / N) + (method == IntervalMethod::wald_cc ? 0.5 / N : 0.0);
      return clip(m - err, m + err);
    }
    case IntervalMethod::wilson:
    case IntervalMethod::wilson_cc: {
      // prop.test's one-sample interval: Yates' 1/2 shifts the point before the score bounds,
      // limited to |k - n/2| (R takes the correction against its default null p = 1/2, so
      // at k = n/2 the corrected interval equals the plain one).
      const double yates = method == IntervalMethod::wilson_cc ? std::min(0.5, std::abs(k - 0.5 * N)) : 0.0;
      const double p_up = m + yates / N, p_lo = m - yates / N;
      const double hi = p_up >= 1.0 ? 1.0 : scoreBound(p_up, N, z, +1.0);
      const double lo = p_lo <= 0.0 ? 0.0 : scoreBound(p_lo, N, z, -1.0);
      return clip(lo, hi);
    }
    case IntervalMethod::agresti_coull: {
      const double n_t = N + z * z, p_t = (k + 0.5 * z * z) / n_t;
      const double err = z * std::sqrt(p_t * (1.0 - p_t) / n_t);
      return clip(p_t - err, p_t + err);
    }
    case IntervalMethod::clopper_pearson: {
      const double lo = successes == 0 ? 0.0 : boost::math::ibeta_inv(k, N - k + 1.0, alpha / 2.0);
      const double hi = successes == n ? 1.0 : boost::math::ibeta_inv(k + 1.0, N - k, 1.0 - alpha / 2.0);
      return clip(lo, hi);
    }
    case IntervalMethod::jeffreys: {
      const double lo = successes == 0 ? 0.0 : boost::math::ibeta_inv(k + 0.5, N - k + 0.5, alpha / 2.0);
      const double hi = successes == n ? 1.0 : boost::math::ibeta_inv(k + 0.5, N - k + 0.5, 1.0 - alpha / 2.0);
      return clip(lo, hi);
    }
  }
  return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
}

}  // namespace bioaware::psychophysics
