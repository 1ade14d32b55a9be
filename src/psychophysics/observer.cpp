// The Weber-fraction observer: closed-form pairwise probability, simulated answers, and the
// expected ranking confusion by quadrature.
#include "bioaware/psychophysics/observer.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "bioaware/core/error.hpp"

namespace bioaware::psychophysics {
namespace {

constexpr int kSpecimens = kSpecimenCount;

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace

double pairwiseCorrectProbability(const WeberObserver& o, int comparison, int standard) {
  const double d = std::abs(std::log(o.stiffness_N_per_m[comparison] / o.stiffness_N_per_m[standard]));
  // ln k_c + w z_c - (ln k_s + w z_s) ~ N(ln k_c - ln k_s, 2 w^2)
  return normalCdf(d / (std::sqrt(2.0) * o.weber_fraction));
}

double discriminationProbability(const WeberObserver& o, double standard_N_per_m, double comparison_N_per_m) {
  return normalCdf(std::abs(std::log(comparison_N_per_m / standard_N_per_m)) / (std::sqrt(2.0) * o.weber_fraction));
}

bool simulateDiscrimination(const WeberObserver& o, double standard_N_per_m, double comparison_N_per_m,
                            std::mt19937_64& rng) {
  std::normal_distribution<double> z(0.0, 1.0);
  const double perceived_c = std::log(comparison_N_per_m) + o.weber_fraction * z(rng);
  const double perceived_s = std::log(standard_N_per_m) + o.weber_fraction * z(rng);
  return (perceived_c < perceived_s) == (comparison_N_per_m < standard_N_per_m);
}

bool simulatePairwise(const WeberObserver& o, int comparison, int standard, std::mt19937_64& rng) {
  return simulateDiscrimination(o, o.stiffness_N_per_m[standard], o.stiffness_N_per_m[comparison], rng);
}

Ranking simulateRanking(const WeberObserver& o, std::mt19937_64& rng) {
  std::normal_distribution<double> z(0.0, 1.0);
  std::array<double, kSpecimens> perceived{};
  for (int i = 0; i < kSpecimens; ++i) perceived[i] = std::log(o.stiffness_N_per_m[i]) + o.weber_fraction * z(rng);
  std::array<int, kSpecimens> order{};
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return perceived[a] < perceived[b]; });
  Ranking ranked_as{};
  for (int pos = 0; pos < kSpecimens; ++pos) ranked_as[order[pos]] = pos;
  return ranked_as;
}

Eigen::Matrix<double, kSpecimens, kSpecimens> expectedRankingConfusion(const WeberObserver& o) {
  // P(i ranked as j) = integral phi(z) PB_j(z) dz, PB_j the probability that exactly j of the
  // other specimens are perceived softer than i's perception ln k_i + w z; Simpson's rule.
  constexpr int steps = 2400;  // even
  constexpr double z_max = 9.0;
  const double h = 2.0 * z_max / steps;
  Eigen::Matrix<double, kSpecimens, kSpecimens> P = Eigen::Matrix<double, kSpecimens, kSpecimens>::Zero();
  for (int i = 0; i < kSpecimens; ++i) {
    for (int s = 0; s <= steps; ++s) {
      const double z = -z_max + s * h;
      const double weight = (s == 0 || s == steps) ? 1.0 : (s % 2 ? 4.0 : 2.0);
      const double phi = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
      std::array<double, kSpecimens> pb{};  // Poisson-binomial by dynamic programming
      pb[0] = 1.0;
      int count = 0;
      for (int j = 0; j < kSpecimens; ++j) {
        if (j == i) continue;
        const double p = normalCdf(z + std::log(o.stiffness_N_per_m[i] / o.stiffness_N_per_m[j]) / o.weber_fraction);
        ++count;
        for (int m = count; m >= 1; --m) pb[m] = pb[m] * (1.0 - p) + pb[m - 1] * p;
        pb[0] *= 1.0 - p;
      }
      for (int j = 0; j < kSpecimens; ++j) P(i, j) += weight * phi * pb[j];
    }
  }
  return P * (h / 3.0);
}

double expectedRankingAccuracy(const WeberObserver& o) {
  return expectedRankingConfusion(o).trace() / kSpecimens;
}

double fitWeberFraction(std::array<double, kSpecimens> stiffness_N_per_m, double total_accuracy) {
  if (!(total_accuracy > 1.0 / kSpecimens && total_accuracy < 1.0)) {
    throw InputError("total_accuracy", "must lie in (0.2, 1), got " + showValue(total_accuracy));
  }
  for (int i = 0; i < kSpecimens; ++i) {
    if (!(stiffness_N_per_m[i] > 0 && std::isfinite(stiffness_N_per_m[i]))) {
      throw InputError("stiffness_N_per_m[" + std::to_string(i) + "]", "must be finite and > 0, got " +
                                                                          showValue(stiffness_N_per_m[i]));
    }
  }
  WeberObserver o{stiffness_N_per_m, 0.0};
  double lo = std::log(1e-3), hi = std::log(10.0);  // accuracy(lo) > target > accuracy(hi)
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    o.weber_fraction = std::exp(mid);
    (expectedRankingAccuracy(o) > total_accuracy ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

}  // namespace bioaware::psychophysics
