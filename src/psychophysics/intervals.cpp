// Wald (4.7), Wilson and the other common binomial intervals for a Bernoulli mean.
#include "bioaware/psychophysics/intervals.hpp"

#include <algorithm>
#include <boost/math/special_functions/beta.hpp>
#include <boost/math/special_functions/erf.hpp>
#include <cmath>
#include <limits>

#include "bioaware/core/error.hpp"

namespace bioaware::psychophysics {

namespace {

struct IntervalMethodWord {
  IntervalMethod method;
  const char* word;
};
constexpr IntervalMethodWord kIntervalMethodWords[] = {
    {IntervalMethod::Wald, "wald"},
    {IntervalMethod::WaldCc, "wald-cc"},
    {IntervalMethod::Wilson, "wilson"},
    {IntervalMethod::WilsonCc, "wilson-cc"},
    {IntervalMethod::AgrestiCoull, "agresti-coull"},
    {IntervalMethod::ClopperPearson, "clopper-pearson"},
    {IntervalMethod::Jeffreys, "jeffreys"},
};

constexpr double kNoBound = std::numeric_limits<double>::quiet_NaN();

void checkSuccesses(std::size_t successes, std::size_t n) {
  if (successes > n) {
    throw InputError("successes", "must not exceed the trials (" + std::to_string(n) + "), got " +
                                      std::to_string(successes));
  }
}

/// One bound of the score interval around p_c (prop.test's form): sign -1 lower, +1 upper.
double scoreBound(double p_c, double n, double z, double sign) {
  const double z22n = z * z / (2.0 * n);
  return (p_c + z22n + sign * z * std::sqrt(p_c * (1.0 - p_c) / n + z22n / (2.0 * n))) / (1.0 + 2.0 * z22n);
}

Interval clipToUnit(double lower, double upper) { return {std::clamp(lower, 0.0, 1.0), std::clamp(upper, 0.0, 1.0)}; }

/// Wilson's score bounds at z, with Yates' shift `yates` (0: plain); a bound whose shifted
/// point leaves (0, 1) is 0 or 1 exactly (0/n, n/n), rather than 1e-17 off.
Interval scoreInterval(double k, double n, double z, double yates) {
  const double m = k / n, p_up = m + yates / n, p_lo = m - yates / n;
  const double upper = p_up >= 1.0 ? 1.0 : scoreBound(p_up, n, z, +1.0);
  const double lower = p_lo <= 0.0 ? 0.0 : scoreBound(p_lo, n, z, -1.0);
  return clipToUnit(lower, upper);
}

}  // namespace

Interval waldInterval(std::size_t successes, std::size_t n, double z) {
  checkSuccesses(successes, n);
  if (n == 0) return {kNoBound, kNoBound};
  const double N = static_cast<double>(n);
  const double m = static_cast<double>(successes) / N;  // m_n
  const double half = z * std::sqrt(m * (1.0 - m) / N);  // (4.7)
  return {std::max(0.0, m - half), std::min(1.0, m + half)};
}

Interval wilsonInterval(std::size_t successes, std::size_t n, double z) {
  checkSuccesses(successes, n);
  if (n == 0) return {kNoBound, kNoBound};
  return scoreInterval(static_cast<double>(successes), static_cast<double>(n), z, 0.0);
}

ProportionEstimate estimateProportion(std::size_t successes, std::size_t n) {
  checkSuccesses(successes, n);
  ProportionEstimate e;
  e.n = n;
  e.correct = successes;
  if (n == 0) {
    e.mean_correct = kNoBound;
    e.wald_95 = e.wilson_95 = {kNoBound, kNoBound};
    return e;
  }
  e.mean_correct = static_cast<double>(successes) / static_cast<double>(n);
  e.wald_95 = waldInterval(successes, n, kThesisZ95);
  // The very computation of `ci --method wilson` at 95 %: one Wilson interval everywhere.
  e.wilson_95 = binomialInterval(successes, n, 0.95, IntervalMethod::Wilson);
  return e;
}

IntervalMethod parseIntervalMethod(const std::string& text, const std::string& field) {
  for (const auto& m : kIntervalMethodWords)
    if (text == m.word) return m.method;
  throw InputError(field, "expected wald|wald-cc|wilson|wilson-cc|agresti-coull|clopper-pearson|jeffreys, got " +
                               showValue(text));
}

std::string toString(IntervalMethod method) {
  for (const auto& m : kIntervalMethodWords)
    if (m.method == method) return m.word;
  return "?";
}

double normalQuantile(double p) { return -std::sqrt(2.0) * boost::math::erfc_inv(2.0 * p); }

Interval binomialInterval(std::size_t successes, std::size_t n, double level, IntervalMethod method) {
  if (n == 0) throw InputError("trials", "must be >= 1, got 0");
  if (n > kMaxTrials) {
    throw InputError("trials", "must be at most " + std::to_string(kMaxTrials) + ", got " + std::to_string(n));
  }
  checkSuccesses(successes, n);
  if (!(level > 0.0 && level < 1.0)) throw InputError("level", "must lie in (0, 1), got " + showValue(level));
  const double N = static_cast<double>(n), k = static_cast<double>(successes);
  const double alpha = 1.0 - level;
  const double z = normalQuantile(1.0 - alpha / 2.0);
  const double m = k / N;
  switch (method) {
    case IntervalMethod::Wald:
    case IntervalMethod::WaldCc: {
      const double err = z * std::sqrt(m * (1.0 - m) / N) + (method == IntervalMethod::WaldCc ? 0.5 / N : 0.0);
      return clipToUnit(m - err, m + err);
    }
    case IntervalMethod::Wilson:
    case IntervalMethod::WilsonCc: {
      // prop.test's one-sample interval: Yates' 1/2 shifts the point before the score bounds,
      // limited to |k - n/2| (R takes the correction against its default null p = 1/2, so
      // at k = n/2 the corrected interval equals the plain one).
      const double yates = method == IntervalMethod::WilsonCc ? std::min(0.5, std::abs(k - 0.5 * N)) : 0.0;
      return scoreInterval(k, N, z, yates);
    }
    case IntervalMethod::AgrestiCoull: {
      const double n_t = N + z * z, p_t = (k + 0.5 * z * z) / n_t;
      const double err = z * std::sqrt(p_t * (1.0 - p_t) / n_t);
      return clipToUnit(p_t - err, p_t + err);
    }
    case IntervalMethod::ClopperPearson: {
      const double lower = successes == 0 ? 0.0 : boost::math::ibeta_inv(k, N - k + 1.0, alpha / 2.0);
      const double upper = successes == n ? 1.0 : boost::math::ibeta_inv(k + 1.0, N - k, 1.0 - alpha / 2.0);
      return clipToUnit(lower, upper);
    }
    case IntervalMethod::Jeffreys: {
      const double lower = successes == 0 ? 0.0 : boost::math::ibeta_inv(k + 0.5, N - k + 0.5, alpha / 2.0);
      const double upper = successes == n ? 1.0 : boost::math::ibeta_inv(k + 0.5, N - k + 0.5, 1.0 - alpha / 2.0);
      return clipToUnit(lower, upper);
    }
  }
  return {kNoBound, kNoBound};
}

}  // namespace bioaware::psychophysics
