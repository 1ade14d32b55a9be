// Psychometric fits in the psychophysics section: the pairwise trials of fig. 4.13 fitted per
// display (JND, Weber fraction), and the coverage study of the bootstrap intervals.
#pragma once

#include <string>
#include <vector>

#include "bioaware/psychophysics/pairwise.hpp"
#include "bioaware/reproduce/report.hpp"

namespace bioaware::reproduce {

/// One display's pairwise trials (the reconstructed trials of fig. 4.13).
struct PairwiseCondition {
  std::string id;      ///< "casr", "fyd", "fyd_vr"
  std::string name;    ///< "discrete CASR"
  std::string colour;  ///< matplotlib colour letter
  double weber_fraction = 0.0;  ///< w of the observer that answered the trials
  std::vector<psychophysics::PairwiseTrial> trials;
};

/// 2AFC Weibull fits of P(correct) against |k_c - k_SS3| (N/m), 999 bootstrap samples (199
/// quick): {"<id>": {fit..., "weber_fraction", "weber_fraction_ci95", "jnd_ci95",
/// "observer_jnd_N_per_m"}}; figures and
/// the plot of the curves with the data; the levels written as psychophysics_<id>_levels.csv.
Json fitPairwiseConditions(Context& ctx, const std::vector<PairwiseCondition>& conditions);

/// The coverage of the 95 % intervals of threshold, width and lapse (profile likelihood, the
/// reported ones, and bootstrap percentiles): 200 seeded simulated experiments (10 levels x 100
/// trials, 999 samples) per sigmoid and experiment type (quick: 20 runs x 99 samples, two of
/// them). {"runs", "bootstrap_samples", "min_coverage", "cases": [..]}.
Json psychometricCoverage(Context& ctx);

}  // namespace bioaware::reproduce
