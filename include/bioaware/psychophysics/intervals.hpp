// Confidence intervals for the mean of a Bernoulli experiment (correct/incorrect answers):
// the normal-approximation (Wald) interval of (4.7) as the thesis, and every common binomial
// interval (Wilson, continuity corrections, Agresti-Coull, Clopper-Pearson, Jeffreys).
#pragma once

#include <cstddef>
#include <string>

namespace bioaware::psychophysics {

/// z_{alpha/2} for alpha = 5% as the thesis takes it "from standard statistical tables" (4.7).
/// Used by (4.7)'s Wald interval only, the thesis's own formula.
inline constexpr double kThesisZ95 = 1.96;
/// The exact quantile Phi^-1(0.975) (normalQuantile(0.975), to the last bit): the z of every
/// Wilson interval, whatever reports it (`wilson_95`, `ci95`, `ci --method wilson`), so one
/// proportion never gets two Wilson intervals differing in the 6th digit.
inline constexpr double kZ95 = 1.959963984540054;

/// A two-sided interval [lower, upper] in the unit of what it bounds: a proportion's here (no
/// unit, inside [0, 1]), a fit parameter's or a stimulus's elsewhere.
struct Interval {
  double lower = 0.0;
  double upper = 0.0;
};

/// (4.7): m_n -/+ z sqrt(m_n (1 - m_n) / N), m_n = successes / n, clipped to [0, 1]
/// (E(X) lies in [0, 1] anyway). Degenerate ([0,0] or [1,1]) at 0/n and n/n: the Wald
/// interval's known defect. n = 0 gives NaN bounds; InputError when successes > n.
Interval waldInterval(std::size_t successes, std::size_t n, double z = kThesisZ95);

/// Wilson's score interval (Wilson 1927): the set of p with |m_n - p| <= z sqrt(p(1-p)/N),
///   (m + z^2/2N -/+ z sqrt(m(1-m)/N + z^2/4N^2)) / (1 + z^2/N);
/// never leaves [0, 1] and never degenerates: 0/n -> [0, z^2/(n+z^2)]. n = 0 gives NaN bounds.
/// At z = kZ95 it is bit for bit binomialInterval(successes, n, 0.95, IntervalMethod::Wilson).
Interval wilsonInterval(std::size_t successes, std::size_t n, double z = kZ95);

/// The mean of n Bernoulli answers with both intervals (the fields are the JSON keys of one
/// comparison of `psychophysics pairwise`).
struct ProportionEstimate {
  std::size_t n = 0;         ///< answers
  std::size_t correct = 0;   ///< answers with X = 1
  double mean_correct = 0.0; ///< m_n of (4.7); NaN when n = 0
  Interval wald_95;          ///< (4.7) as the thesis: z = 1.96
  Interval wilson_95;        ///< Wilson, z = kZ95
};

/// m_n with (4.7)'s Wald interval at kThesisZ95 and Wilson's at kZ95. InputError when
/// successes > n; n = 0 gives NaN everywhere.
ProportionEstimate estimateProportion(std::size_t successes, std::size_t n);

/// The binomial intervals of `psychophysics ci --method`, with R's conventions (the `cards`
/// package's proportion_ci_*, which call stats::prop.test and stats::binom.test).
enum class IntervalMethod {
  Wald,            ///< m -/+ z sqrt(m(1-m)/n)  (4.7) with the exact z, clipped to [0, 1]
  WaldCc,          ///< m -/+ (z sqrt(m(1-m)/n) + 1/(2n)), clipped
  Wilson,          ///< score interval (Wilson 1927)
  WilsonCc,        ///< score interval with Yates' correction as prop.test (Newcombe 1998, method 4)
  AgrestiCoull,    ///< Wald on n~ = n + z^2, p~ = (k + z^2/2)/n~, clipped
  ClopperPearson,  ///< exact: Beta(a/2; k, n-k+1), Beta(1-a/2; k+1, n-k) quantiles
  Jeffreys,        ///< Beta(k+1/2, n-k+1/2) quantiles; lower 0 at k = 0, upper 1 at k = n
};

/// "wald" | "wald-cc" | "wilson" | "wilson-cc" | "agresti-coull" | "clopper-pearson" | "jeffreys";
/// InputError(field, ...) naming the value otherwise.
IntervalMethod parseIntervalMethod(const std::string& text, const std::string& field);
/// The method's word, as `--ci`/`--method` take it and `ci_method` prints it ("wald-cc").
std::string toString(IntervalMethod method);

/// The largest trial count binomialInterval takes: 10^15, below 2^53, so that every count
/// is exact as a double and Boost's incomplete-beta inverses stay accurate.
inline constexpr std::size_t kMaxTrials = 1000000000000000ULL;

/// The two-sided `level` interval (0 < level < 1) for k successes in n trials, always inside
/// [0, 1]. InputError naming `trials` (n = 0 or n > kMaxTrials), `successes` (k > n) or `level`.
Interval binomialInterval(std::size_t successes, std::size_t n, double level, IntervalMethod method);

/// Standard normal quantile Phi^-1(p), 0 < p < 1 (Boost.Math).
double normalQuantile(double p);

}  // namespace bioaware::psychophysics
