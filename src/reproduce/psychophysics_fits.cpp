// The psychometric fits of the psychophysics section: fig. 4.13's displays and the coverage
// study of the fit's bootstrap intervals.
#include "psychophysics_fits.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "bioaware/psychophysics/intervals.hpp"
#include "bioaware/psychophysics/json.hpp"
#include "bioaware/psychophysics/psychometric_fit.hpp"
#include "bioaware/psychophysics/specimens.hpp"

namespace bioaware::reproduce {
namespace {

namespace psy = bioaware::psychophysics;

/// The pairwise trials as 2AFC levels: stimulus |k_c - k_s| in N/m, pooled per comparison.
std::vector<psy::StimulusLevel> discriminationLevels(const std::vector<psy::PairwiseTrial>& trials) {
  const auto& k = psy::kTable41Stiffness_N_per_m;
  std::vector<psy::StimulusLevel> rows;
  for (const auto& t : trials)
    rows.push_back({std::abs(k[t.comparison] - k[psy::kStandard]), t.correct ? 1u : 0u, 1u});
  return psy::poolLevels(rows);
}

}  // namespace

Json fitPairwiseConditions(Context& ctx, const std::vector<PairwiseCondition>& conditions) {
  const bool write = std::filesystem::is_directory(ctx.outDir());
  const double standard = psy::kTable41Stiffness_N_per_m[psy::kStandard];
  psy::PsychometricModel model;  // 2AFC Weibull: P(correct) rises from 1/2 with the difference
  psy::FitOptions options;
  options.bootstrap_samples = ctx.quick() ? 199 : 999;
  options.seed = 413;
  Plot plot{"fig4_13_psychometric.png", "Pairwise discrimination against SS3: psychometric fits (cf. fig. 4.13)",
            "stiffness difference |k - k_SS3| (N/m)", "fraction correct", false, {}, ""};
  Json out = Json::object();
  for (const auto& c : conditions) {
    const auto levels = discriminationLevels(c.trials);
    if (write) {
      std::ofstream f(ctx.outDir() + "/psychophysics_" + c.id + "_levels.csv");
      f << "stimulus,n_correct,n_total\n";
      f.precision(17);
      for (const auto& l : levels) f << l.stimulus << ',' << l.n_correct << ',' << l.n_total << '\n';
    }
    const auto fit = psy::fitPsychometric(model, levels, options);
    Json j = psy::toJson(fit);
    j["threshold_N_per_m"] = fit.threshold_stimulus;  // Weibull: m is ln(N/m), this e^m
    const psy::Interval& jnd_ci = fit.jnd_stimulus_ci95;
    j["jnd_ci95"] = psy::intervalPair(jnd_ci);
    j["weber_fraction"] = numberOrNull(fit.jnd / standard);
    j["weber_fraction_ci95"] = psy::intervalPair({jnd_ci.lower / standard, jnd_ci.upper / standard});
    j["sigmoid"] = "weibull";
    j["experiment"] = "2afc";
    j["bootstrap_samples"] = options.bootstrap_samples;
    // The simulated observer's own JND for a stiffer comparison: Phi(ln(1 + d/k)/(sqrt 2 w)) = 0.75.
    j["observer_jnd_N_per_m"] = standard * std::expm1(std::sqrt(2.0) * c.weber_fraction * psy::normalQuantile(0.75));
    out[c.id] = j;
    const std::string note = " of the reconstructed pairwise trials (simulated by the observer fitted to the ranking "
                             "table; the thesis reports no JND)";
    ctx.addFigure({"fig4.13." + c.id + ".jnd", c.name + " JND at 75 % correct, 2AFC Weibull fit" + note,
                   std::nullopt, fit.jnd, "N/m", "lower", "prediction", "fitted_observer"});
    ctx.addFigure({"fig4.13." + c.id + ".weber", c.name + " Weber fraction JND / k_SS3" + note, std::nullopt,
                   fit.jnd / standard, "fraction", "lower", "prediction", "fitted_observer"});
    Plot::Series data{c.name + " reconstructed trials", {}, {}, c.colour + "o"};
    for (const auto& l : levels) {
      data.x.push_back(l.stimulus);
      data.y.push_back(static_cast<double>(l.n_correct) / l.n_total);
    }
    Plot::Series curve{c.name + " fit (JND " + std::to_string(fit.jnd).substr(0, 4) + " N/m)", {}, {}, c.colour + "-"};
    for (int i = 0; i <= 120; ++i) {
      const double x = 0.5 * std::pow(120.0, i / 120.0);  // 0.5 .. 60 N/m
      curve.x.push_back(x);
      curve.y.push_back(psy::psychometric(model, fit.params(), x));
    }
    plot.series.push_back(data);
    plot.series.push_back(curve);
  }
  plot.caption = "2AFC Weibull fits (psignifit 4 parameterisation, ML, " + std::to_string(options.bootstrap_samples) +
                 " parametric bootstrap samples) of the reconstructed pairwise trials of each display; "
                 "SS4, SS2, SS1 and SS5 differ from SS3 by 10, 18, 51 and 53 N/m.";
  ctx.addPlot(plot);
  return out;
}

namespace {

/// One case of the coverage study: a sigmoid, an experiment type and the truth.
struct CoverageCase {
  psy::Sigmoid sigmoid;
  std::string experiment;
  psy::PsychometricModel model;
  psy::PsychometricParams truth;
};

/// Run r of a case: a seeded simulated experiment, fitted; whether each interval holds the
/// truth (profile m, w, lambda; bootstrap m, w, lambda). Depends on (case, r) alone, so the
/// runs can go in any order and on any thread.
std::array<int, 6> coverageRun(const CoverageCase& c, int r, int samples, int trials) {
  std::mt19937_64 rng(100000 + 1000 * static_cast<int>(c.sigmoid) + r);
  std::vector<psy::StimulusLevel> levels;
  for (int i = 0; i < 10; ++i) {  // F ~ 0.05 up to the asymptote (F > 0.99), where lambda shows
    const double sv = c.truth.threshold + c.truth.width * (-0.8 + 2.1 * i / 9.0);
    const double x = psy::usesLogStimulus(c.sigmoid) ? std::exp(sv) : sv;
    const double p = psy::psychometric(c.model, c.truth, x);
    levels.push_back({x, static_cast<std::size_t>(std::binomial_distribution<long long>(trials, p)(rng)),
                      static_cast<std::size_t>(trials)});
  }
  psy::FitOptions o;
  o.bootstrap_samples = samples;
  o.seed = 7 + r;
  const auto fit = psy::fitPsychometric(c.model, levels, o);
  auto inside = [](const psy::Interval& i, double v) { return i.lower <= v && v <= i.upper ? 1 : 0; };
  return {inside(fit.profile_ci.threshold, c.truth.threshold), inside(fit.profile_ci.width, c.truth.width),
          inside(fit.profile_ci.lapse, c.truth.lapse),         inside(fit.bootstrap_ci.threshold, c.truth.threshold),
          inside(fit.bootstrap_ci.width, c.truth.width),       inside(fit.bootstrap_ci.lapse, c.truth.lapse)};
}

}  // namespace

Json psychometricCoverage(Context& ctx) {
  using psy::Sigmoid;
  const bool quick = ctx.quick();
  const int runs = quick ? 20 : 200, samples = quick ? 99 : 999, trials = 100;
  std::vector<Sigmoid> sigmoids = {Sigmoid::Norm,  Sigmoid::Logistic, Sigmoid::Gumbel, Sigmoid::ReverseGumbel,
                                   Sigmoid::TDist, Sigmoid::Weibull,  Sigmoid::LogNormal};
  std::vector<std::string> experiments = {"2afc", "nafc:4", "yesno", "equal-asymptote"};
  std::vector<CoverageCase> studied;
  for (const auto s : sigmoids) {
    for (const auto& e : experiments) {
      if (quick && !((s == Sigmoid::Weibull && e == "2afc") || (s == Sigmoid::Norm && e == "yesno"))) continue;
      CoverageCase c{s, e, {}, {1.0, 1.0, 0.02, 0.1}};  // threshold, width in s = x or ln x
      c.model.sigmoid = s;
      psy::parseExperiment(e, "experiment", c.model);
      c.truth.guess = psy::guessOf(c.model, c.truth);
      studied.push_back(c);
    }
  }
  // Why this section took 111 s: 28 cases x 200 runs, each a fit whose 999 bootstrap refits
  // are 999 L-BFGS searches (~19 ms a fit, the logarithms of the likelihood most of it). The
  // 5600 fits are independent: spread over every core (oneTBB), counted in order afterwards,
  // so the figures are those of one core.
  const std::size_t total = studied.size() * static_cast<std::size_t>(runs);
  std::vector<std::array<int, 6>> hits(total);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, total, 1), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k != range.end(); ++k) {
      hits[k] = coverageRun(studied[k / runs], static_cast<int>(k % runs), samples, trials);
    }
  });
  Json cases = Json::array();
  double worst = 1.0, worst_bootstrap = 1.0;
  for (std::size_t ci = 0; ci < studied.size(); ++ci) {
    std::array<int, 6> covered{};
    for (int r = 0; r < runs; ++r)
      for (int k = 0; k < 6; ++k) covered[k] += hits[ci * runs + r][k];
    const Sigmoid s = studied[ci].sigmoid;
    const std::string& e = studied[ci].experiment;
    std::array<double, 6> c{};
    for (int k = 0; k < 6; ++k) c[k] = static_cast<double>(covered[k]) / runs;
    worst = std::min({worst, c[0], c[1], c[2]});
    worst_bootstrap = std::min({worst_bootstrap, c[3], c[4], c[5]});
    cases.push_back({{"sigmoid", psy::toString(s)},
                     {"experiment", e},
                     {"profile", {{"threshold", c[0]}, {"width", c[1]}, {"lapse", c[2]}}},
                     {"bootstrap", {{"threshold", c[3]}, {"width", c[4]}, {"lapse", c[5]}}}});
    ctx.progress() << "psychometric coverage " << psy::toString(s) << " " << e << ": profile " << c[0] << " " << c[1]
                   << " " << c[2] << ", bootstrap " << c[3] << " " << c[4] << " " << c[5] << "\n";
  }
  ctx.addRegime({"simulated", "simulated psychometric experiments with a known truth (threshold 1, width 1, lapse 0.02)",
                 {{"runs_per_case", runs}, {"bootstrap_samples", samples}, {"levels", 10}, {"trials_per_level", trials},
                  {"cases", quick ? "weibull 2afc, norm yesno" : "every sigmoid x 2afc, nafc:4, yesno, equal-asymptote"}}});
  ctx.addFigure({"psychometric.coverage.min",
                 "smallest coverage of the reported 95 % intervals (profile likelihood: threshold, width, lapse) over " +
                     std::to_string(runs) + " simulated experiments per sigmoid and experiment type (required: >= 0.9)",
                 std::nullopt, worst, "fraction", "higher", "prediction", "simulated"});
  ctx.addFigure({"psychometric.coverage.bootstrap_min",
                 "smallest coverage of the parametric-bootstrap percentile intervals, same experiments (not reported "
                 "by the fit: the lapse's undercovers)",
                 std::nullopt, worst_bootstrap, "fraction", "higher", "prediction", "simulated"});
  return Json{{"runs", runs},
              {"bootstrap_samples", samples},
              {"levels", 10},
              {"trials_per_level", trials},
              {"levels_span", "threshold - 0.8 width .. threshold + 1.3 width (s = x or ln x)"},
              {"truth", {{"threshold", 1.0}, {"width", 1.0}, {"lapse", 0.02}, {"guess_yesno", 0.1}}},
              {"min_coverage", worst},
              {"min_coverage_bootstrap", worst_bootstrap},
              {"cases", cases}};
}

}  // namespace bioaware::reproduce
