// A simulated observer for the protocols: a Weber-fraction (log-normal Thurstonian) observer
// who perceives ln k + w z, z ~ N(0,1) independently per presentation, and answers from it.
#pragma once

#include <array>
#include <random>

#include "bioaware/psychophysics/ranking.hpp"
#include "bioaware/psychophysics/specimens.hpp"

namespace bioaware::psychophysics {

/// Model of the observer: the specimens' stiffness and the Weber fraction w (the standard
/// deviation of the perceived log-stiffness; a just-noticeable ratio of about e^w).
struct WeberObserver {
  std::array<double, kSpecimenCount> stiffness_N_per_m = kTable41Stiffness_N_per_m;
  double weber_fraction = 0.1;
};

/// P(X = 1) for a pair: Phi(|ln k_c - ln k_s| / (sqrt(2) w)) (difference of two perceptions).
double pairwiseCorrectProbability(const WeberObserver& observer, int comparison, int standard);

/// P(correct) for any two stiffnesses (N/m): Phi(|ln k_c - ln k_s| / (sqrt(2) w)).
double discriminationProbability(const WeberObserver& observer, double standard_N_per_m, double comparison_N_per_m);
/// One answer for two stiffnesses: true when the softer one is named.
bool simulateDiscrimination(const WeberObserver& observer, double standard_N_per_m, double comparison_N_per_m,
                            std::mt19937_64& rng);

/// One pairwise answer drawn from the model: true when the softer specimen is named.
bool simulatePairwise(const WeberObserver& observer, int comparison, int standard,
                      std::mt19937_64& rng);

/// One ranking drawn from the model: ranked_as[i] = rank of specimen i's perceived stiffness.
Ranking simulateRanking(const WeberObserver& observer, std::mt19937_64& rng);

/// Expected confusion fractions P(specimen i ranked as j), by quadrature over specimen i's
/// perception and the Poisson-binomial count of the others perceived softer (rows sum to 1).
Eigen::Matrix<double, kSpecimenCount, kSpecimenCount> expectedRankingConfusion(
    const WeberObserver& observer);

/// Expected total ranking accuracy: the mean of the diagonal of expectedRankingConfusion.
double expectedRankingAccuracy(const WeberObserver& observer);

/// The Weber fraction whose expected total ranking accuracy equals `total_accuracy`
/// (bisection on ln w over [1e-3, 10]; the accuracy falls from 1 to 1/5 as w grows).
/// InputError naming `total_accuracy` unless 0.2 < total_accuracy < 1, and
/// `stiffness_N_per_m[i]` unless each is finite and > 0.
double fitWeberFraction(std::array<double, kSpecimenCount> stiffness_N_per_m, double total_accuracy);

}  // namespace bioaware::psychophysics
