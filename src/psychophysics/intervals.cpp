// Wald (4.7) and Wilson intervals for a Bernoulli mean.
#include "bioaware/psychophysics/intervals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

}  // namespace bioaware::psychophysics
