// psychophysics benchmarks: the 2AFC Weibull fit of 10 levels x 40 trials with 999 bootstrap
// samples (refits warm-started at the ML estimate) against the same fit whose every refit
// starts from the grid search, as a first fit does.
#include <cmath>
#include <random>

#include "bioaware/psychophysics/psychometric_fit.hpp"
#include "paired.hpp"

namespace bioaware::bench {
namespace {

using namespace bioaware::psychophysics;

struct FitInputs {
  PsychometricModel model;
  std::vector<StimulusLevel> levels;
  FitInputs() {
    model.sigmoid = Sigmoid::weibull;
    const PsychometricParams truth{std::log(20.0), 1.2, 0.02, 0.5};  // a JND near 20 N/m
    std::mt19937_64 rng(18);
    for (int i = 0; i < 10; ++i) {
      const double x = 20.0 * std::exp(1.2 * (-0.8 + 1.7 * i / 9.0));
      const double p = psychometric(model, truth, x);
      levels.push_back({x, static_cast<std::size_t>(std::binomial_distribution<long long>(40, p)(rng)), 40});
    }
  }
};

const FitInputs& fitInputs() {
  static const FitInputs in;
  return in;
}

}  // namespace

void registerPsychophysics() {
  add({"psychophysics/fit_2afc_weibull",
       "same fit and 999-sample bootstrap, each refit from the grid (no warm start)",
       [](benchmark::State& state) {
         const auto& in = fitInputs();
         FitOptions o;
         o.bootstrap_samples = 999;
         for (auto _ : state) benchmark::DoNotOptimize(fitPsychometric(in.model, in.levels, o));
         state.SetLabel("10 levels x 40 trials, 999 bootstrap samples");
       },
       [](benchmark::State& state) {
         const auto& in = fitInputs();
         const FitBounds b = fitBounds(in.model, in.levels);
         for (auto _ : state) {
           const auto best = fitMaximumLikelihood(in.model, in.levels, b);
           std::mt19937_64 rng(1);
           std::vector<StimulusLevel> sample = in.levels;
           double sum = 0;
           for (int k = 0; k < 999; ++k) {
             for (auto& l : sample) {
               const double p = psychometric(in.model, best, l.stimulus);
               l.n_correct = static_cast<std::size_t>(std::binomial_distribution<long long>(l.n_total, p)(rng));
             }
             sum += fitMaximumLikelihood(in.model, sample, b).threshold;
           }
           benchmark::DoNotOptimize(sum);
         }
       },
       {}});
}

}  // namespace bioaware::bench
