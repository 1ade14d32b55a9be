// Confidence intervals for the mean of a Bernoulli experiment (correct/incorrect answers):
// the normal-approximation (Wald) interval of (4.7) as the thesis, and every common binomial
// interval (Wilson, continuity corrections, Agresti-Coull, Clopper-Pearson, Jeffreys).
#pragma once

#include <cstddef>
#include <string>

namespace bioaware::psychophysics {

/// z_{alpha/2} for alpha = 5% as the thesis takes it "from standard statistical tables" (4.7);
/// the exact quantile is 1.959963985 (the difference moves a bound by < 2e-6 at N = 30).
inline constexpr double kThesisZ95 = 1.96;

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// (4.7): m_n -/+ z sqrt(m_n (1 - m_n) / N), m_n = successes / n, clipped to [0, 1]
/// (E(X) lies in [0, 1] anyway). Degenerate ([0,0] or [1,1]) at 0/n and n/n: the Wald
/// interval's known defect. n = 0 gives NaN bounds.
Interval waldInterval(std::size_t successes, std::size_t n, double z = kThesisZ95);

/// Wilson's score interval (Wilson 1927): the set of p with |m_n - p| <= z sqrt(p(1-p)/N),
///   centre (m + z^2/2N) / (1 + z^2/N),  half-width z/(1 + z^2/N) sqrt(m(1-m)/N + z^2/4N^2);
/// never leaves [0, 1] and never degenerates: 0/n -> [0, z^2/(n+z^2)]. n = 0 gives NaN bounds.
Interval wilsonInterval(std::size_t successes, std::size_t n, double z = kThesisZ95);

/// The mean of n Bernoulli answers with both intervals.
struct ProportionEstimate {
  std::size_t n = 0;
  std::size_t successes = 0;
  double mean = 0.0;  ///< m_n of (4.7); NaN when n = 0
  Interval wald;
  Interval wilson;
};

ProportionEstimate estimateProportion(std::size_t successes, std::size_t n, double z = kThesisZ95);

/// The binomial intervals of `psychophysics ci --method`, with R's conventions (the `cards`
/// package's proportion_ci_*, which call stats::prop.test and stats::binom.test).
enum class IntervalMethod {
  wald,            ///< m -/+ z sqrt(m(1-m)/n)  (4.7) with the exact z, clipped to [0, 1]
  wald_cc,         ///< m -/+ (z sqrt(m(1-m)/n) + 1/(2n)), clipped
  wilson,          ///< score interval (Wilson 1927)
  wilson_cc,       ///< score interval with Yates' correction as prop.test (Newcombe 1998, method 4)
  agresti_coull,   ///< Wald on n~ = n + z^2, p~ = (k + z^2/2)/n~, clipped
  clopper_pearson, ///< exact: Beta(a/2; k, n-k+1), Beta(1-a/2; k+1, n-k) quantiles
  jeffreys,        ///< Beta(k+1/2, n-k+1/2) quantiles; lower 0 at k = 0, upper 1 at k = n
};

/// "wald" | "wald-cc" | "wilson" | "wilson-cc" | "agresti-coull" | "clopper-pearson" | "jeffreys";
/// InputError(option, ...) naming the value otherwise.
IntervalMethod parseIntervalMethod(const std::string& text, const std::string& option);
std::string intervalMethodName(IntervalMethod method);

/// The two-sided `level` interval (0 < level < 1) for k successes in n trials, always inside
/// [0, 1]. Throws InputError when n = 0, k > n or the level is outside (0, 1).
Interval binomialInterval(std::size_t successes, std::size_t n, double level, IntervalMethod method);

/// Standard normal quantile Phi^-1(p), 0 < p < 1 (Boost.Math).
double normalQuantile(double p);

}  // namespace bioaware::psychophysics
