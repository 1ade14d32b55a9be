// The psychometric fit: binomial likelihood with its analytic gradient, the psignifit box, a
// grid search, NLopt's bounded L-BFGS, and the warm-started parametric bootstrap.
#include "bioaware/psychophysics/psychometric_fit.hpp"

#include <nlopt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/psychophysics/intervals.hpp"

#include <boost/math/special_functions/gamma.hpp>

namespace bioaware::psychophysics {
namespace {

constexpr double kNotEstimated = std::numeric_limits<double>::quiet_NaN();
/// Psi is kept inside [eps, 1 - eps] in the logarithms: a fit with no lapse predicts exactly
/// 0 or 1 far from threshold, where one contrary answer would otherwise give -inf.
constexpr double kEps = 1e-12;
/// Stored (step, gradient-change) pairs of the L-BFGS searches (localSearch).
constexpr unsigned kLbfgsMemory = 500;

/// The data in the sigmoid's stimulus s and the model's constants, laid out once per fit;
/// the parameters are optimised in units of the data spread (u = (m - centre)/D, v = w/D) so
/// that every coordinate is of order one for the optimiser.
struct Problem {
  PsychometricModel model;
  SigmoidCore core;
  std::vector<double> s, k, n;
  double centre = 0.0, spread = 1.0;
  FitBounds bounds;
  int dims = 3;  ///< u, v, lambda (+ gamma for yes/no)
  long evaluations = 0;

  Problem(const PsychometricModel& m, const std::vector<StimulusLevel>& levels, const FitBounds& b)
      : model(m), core(sigmoidCore(m)), bounds(b) {
    for (const auto& l : levels) {
      s.push_back(core.log_stimulus ? std::log(l.stimulus) : l.stimulus);
      k.push_back(static_cast<double>(l.n_correct));
      n.push_back(static_cast<double>(l.n_total));
    }
    centre = 0.5 * (b.threshold_lo + b.threshold_hi);
    spread = std::max(b.width_hi / 3.0, 1e-300);
    dims = m.experiment == ExperimentType::YesNo ? 4 : 3;
  }

  PsychometricParams params(const double* x) const {
    PsychometricParams p;
    p.threshold = centre + spread * x[0];
    p.width = spread * x[1];
    p.lapse = x[2];
    p.guess = dims == 4 ? x[3] : guessOf(model, p);
    return p;
  }
  void pack(const PsychometricParams& p, double* x) const {
    x[0] = (p.threshold - centre) / spread;
    x[1] = p.width / spread;
    x[2] = p.lapse;
    if (dims == 4) x[3] = p.guess;
  }
  void box(double* lo, double* hi) const {
    lo[0] = (bounds.threshold_lo - centre) / spread;
    hi[0] = (bounds.threshold_hi - centre) / spread;
    lo[1] = bounds.width_lo / spread;
    hi[1] = bounds.width_hi / spread;
    lo[2] = 0.0;
    // gamma = lambda: 1 - 2 lambda must stay > 0 for the function to rise at all.
    hi[2] = model.experiment == ExperimentType::EqualAsymptote ? std::min(bounds.lapse_hi, 0.4999) : bounds.lapse_hi;
    if (dims == 4) {
      lo[3] = 0.0;
      hi[3] = bounds.guess_hi;
    }
  }

  /// Negative log-likelihood (without the binomial coefficients) and its gradient in x.
  double nll(const double* x, double* grad) {
    ++evaluations;
    const double m = centre + spread * x[0], w = spread * x[1], lambda = x[2];
    const bool equal = model.experiment == ExperimentType::EqualAsymptote;
    const double gamma = dims == 4 ? x[3] : (equal ? lambda : 1.0 / model.alternatives);
    const double a = 1.0 - lambda - gamma;
    double f = 0.0;
    std::array<double, 4> g{};
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double z = core.C * (s[i] - m) / w + core.z0;
      double F = 0.0, G_prime = 0.0;
      if (grad) coreCdfAndDensity(core.sigmoid, z, F, G_prime);
      else F = coreCdf(core.sigmoid, z);
      const double psi = std::clamp(gamma + a * F, kEps, 1.0 - kEps);
      const double fails = n[i] - k[i];
      f -= (k[i] > 0 ? k[i] * std::log(psi) : 0.0) + (fails > 0 ? fails * std::log1p(-psi) : 0.0);
      if (!grad) continue;
      const double r = k[i] / psi - fails / (1.0 - psi);  // d ln L / d Psi
      const double dens = a * G_prime;
      g[0] -= r * dens * (-core.C / w) * spread;        // dPsi/dm, m = centre + D u
      g[1] -= r * dens * (-(z - core.z0) / w) * spread;  // dPsi/dw, w = D v
      g[2] -= r * (equal ? 1.0 - 2.0 * F : -F);          // dPsi/dlambda
      if (dims == 4) g[3] -= r * (1.0 - F);              // dPsi/dgamma
    }
    if (grad) std::copy(g.begin(), g.begin() + dims, grad);
    return f;
  }
};

double nloptObjective(unsigned, const double* x, double* grad, void* data) {
  return static_cast<Problem*>(data)->nll(x, grad);
}

/// Best grid point: F is computed once per (threshold, width) and level, lapse and guess
/// then only rescale it.
void gridStart(Problem& pr, double* best) {
  constexpr int kThresholds = 31, kWidths = 21;
  constexpr std::array<double, 6> kLapses = {0.0, 0.01, 0.03, 0.06, 0.12, 0.25};
  constexpr std::array<double, 6> kGuesses = {0.0, 0.02, 0.05, 0.1, 0.2, 0.4};
  std::array<double, 4> lo{}, hi{};
  pr.box(lo.data(), hi.data());
  const std::size_t L = pr.s.size();
  std::vector<double> F(L);
  double best_f = std::numeric_limits<double>::infinity();
  const bool equal = pr.model.experiment == ExperimentType::EqualAsymptote;
  const int guesses = pr.dims == 4 ? static_cast<int>(kGuesses.size()) : 1;
  for (int a = 0; a < kThresholds; ++a) {
    const double u = lo[0] + (hi[0] - lo[0]) * a / (kThresholds - 1);
    for (int b = 0; b < kWidths; ++b) {
      const double v = lo[1] * std::pow(hi[1] / lo[1], static_cast<double>(b) / (kWidths - 1));
      const double m = pr.centre + pr.spread * u, w = pr.spread * v;
      for (std::size_t i = 0; i < L; ++i) F[i] = coreCdf(pr.core.sigmoid, pr.core.C * (pr.s[i] - m) / w + pr.core.z0);
      for (double lambda : kLapses) {
        if (lambda > hi[2]) continue;
        for (int c = 0; c < guesses; ++c) {
          const double gamma = pr.dims == 4 ? kGuesses[c] : (equal ? lambda : 1.0 / pr.model.alternatives);
          double f = 0.0;
          for (std::size_t i = 0; i < L; ++i) {
            const double psi = std::clamp(gamma + (1.0 - lambda - gamma) * F[i], kEps, 1.0 - kEps);
            f -= pr.k[i] * std::log(psi) + (pr.n[i] - pr.k[i]) * std::log1p(-psi);
          }
          if (f < best_f) {
            best_f = f;
            best[0] = u;
            best[1] = v;
            best[2] = lambda;
            if (pr.dims == 4) best[3] = kGuesses[c];
          }
        }
      }
    }
  }
}

/// Bounded L-BFGS from x (clipped into the box); x holds the optimum on return. With
/// `fixed` >= 0 that coordinate is held at x[fixed] (NLopt fixes a coordinate whose bounds meet).
double localSearch(Problem& pr, double* x, int fixed = -1) {
  std::array<double, 4> lo{}, hi{};
  pr.box(lo.data(), hi.data());
  if (fixed >= 0) lo[fixed] = hi[fixed] = x[fixed];
  for (int d = 0; d < pr.dims; ++d) x[d] = std::clamp(x[d], lo[d], hi[d]);
  nlopt_opt opt = nlopt_create(NLOPT_LD_LBFGS, static_cast<unsigned>(pr.dims));
  if (!opt) throw std::runtime_error("fitMaximumLikelihood: NLopt could not create its optimiser");
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, nloptObjective, &pr);
  nlopt_set_ftol_rel(opt, 1e-12);
  nlopt_set_xtol_rel(opt, 1e-9);
  nlopt_set_maxeval(opt, 2000);
  // L-BFGS memory: NLopt sizes it by maxeval (2000 pairs) unless told, and allocates and
  // zeroes that much (48 KB) for every search; this fit runs ~1100 searches. 500 pairs keep
  // every search's whole history as before (the longest of the reproduction's 6.5 million
  // searches took 158 evaluations, so < 158 iterations): the same iterates, bit for bit.
  nlopt_set_vector_storage(opt, kLbfgsMemory);
  double f = 0.0;
  std::array<double, 4> start{};
  std::copy(x, x + pr.dims, start.begin());
  const nlopt_result r = nlopt_optimize(opt, x, &f);
  nlopt_destroy(opt);
  if (r < 0 || !std::isfinite(f)) {  // keep the start
    std::copy(start.begin(), start.begin() + pr.dims, x);
    f = pr.nll(x, nullptr);
  }
  return f;
}

/// The profile-likelihood interval of coordinate j: the values where the minimum of the
/// negative log-likelihood over the other coordinates rises by cut above the optimum,
/// bracketed by doubling steps outward and refined by bisection, each profile point warm-
/// started from the nearest one solved; a box border when the profile stays below.
Interval profileInterval(Problem& pr, const std::array<double, 4>& best, double f_best, int j, double cut) {
  std::array<double, 4> lo{}, hi{};
  pr.box(lo.data(), hi.data());
  const double target = f_best + cut;
  double ends[2];
  for (int side = 0; side < 2; ++side) {
    const double border = side ? hi[j] : lo[j];
    std::array<double, 4> inside = best;  // the last profile point below the target
    // First steps: 1 % of the data spread (threshold), 2 % of the width, 0.005 (rates).
    double step = j == 0 ? 0.01 : j == 1 ? 0.02 * best[1] : 0.005;
    double in_v = best[j], out_v = border;
    bool bracketed = false;
    for (int k = 0; k < 40; ++k) {
      const double v = side ? std::min(in_v + step, border) : std::max(in_v - step, border);
      std::array<double, 4> x = inside;
      x[j] = v;
      const double f = localSearch(pr, x.data(), j);
      if (f > target) {
        out_v = v;
        bracketed = true;
        break;
      }
      inside = x;
      in_v = v;
      if (v == border) break;
      step *= 2.0;
    }
    if (!bracketed) {
      ends[side] = border;
      continue;
    }
    for (int k = 0; k < 30; ++k) {
      const double v = 0.5 * (in_v + out_v);
      std::array<double, 4> x = inside;
      x[j] = v;
      const double f = localSearch(pr, x.data(), j);
      if (f > target) {
        out_v = v;
      } else {
        inside = x;
        in_v = v;
      }
      if (std::abs(out_v - in_v) <= 1e-9 * (1.0 + std::abs(in_v))) break;
    }
    ends[side] = 0.5 * (in_v + out_v);
  }
  return {ends[0], ends[1]};
}

double quantile(std::vector<double> v, double p) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNotEstimated;
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * p;  // type 7 (R's default)
  const std::size_t i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (h - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

Interval percentile(const std::vector<double>& v, double level, std::size_t needed) {
  const auto finite = static_cast<std::size_t>(std::count_if(v.begin(), v.end(), [](double x) { return std::isfinite(x); }));
  if (finite < needed) return {kNotEstimated, kNotEstimated};
  return {quantile(v, 0.5 * (1.0 - level)), quantile(v, 0.5 * (1.0 + level))};
}

/// Each row's stimulus finite (> 0 on ln x) and counts within n_correct <= n_total <= kMaxLevelTrials.
void checkLevelRows(const std::vector<StimulusLevel>& rows, const PsychometricModel& model) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const std::string at = "[" + std::to_string(i) + "]";
    if (!std::isfinite(r.stimulus)) throw InputError("stimulus" + at, "must be finite, got " + showValue(r.stimulus));
    if (usesLogStimulus(model.sigmoid) && !(r.stimulus > 0.0)) {
      throw InputError("stimulus" + at, "the " + toString(model.sigmoid) + " sigmoid works on ln x and needs a stimulus > 0, got " +
                                            showValue(r.stimulus));
    }
    if (r.n_total > kMaxLevelTrials) {
      throw InputError("n_total" + at, "must be at most " + std::to_string(kMaxLevelTrials) + ", got " + std::to_string(r.n_total));
    }
    if (r.n_correct > r.n_total) {
      throw InputError("n_correct" + at, std::to_string(r.n_correct) + " exceeds n_total " + std::to_string(r.n_total));
    }
  }
}

/// deviance() with the model's core computed once (the bootstrap calls it per refit).
double devianceWithCore(const SigmoidCore& core, const PsychometricModel& model, const PsychometricParams& p,
                        const std::vector<StimulusLevel>& levels) {
  double d = 0.0;
  for (const auto& l : levels) {
    const double psi = std::clamp(psychometric(core, model, p, l.stimulus), kEps, 1.0 - kEps);
    const double n = static_cast<double>(l.n_total), k = static_cast<double>(l.n_correct);
    if (k > 0) d += k * std::log(k / (n * psi));
    if (n > k) d += (n - k) * std::log((n - k) / (n * (1.0 - psi)));
  }
  return 2.0 * d;
}

}  // namespace

std::vector<StimulusLevel> poolLevels(const std::vector<StimulusLevel>& rows) {
  std::map<double, StimulusLevel> pooled;
  for (const auto& r : rows) {
    if (r.n_total == 0) continue;
    auto& p = pooled[r.stimulus];
    p.stimulus = r.stimulus;
    p.n_correct += r.n_correct;
    p.n_total += r.n_total;
  }
  std::vector<StimulusLevel> out;
  for (const auto& [x, l] : pooled) out.push_back(l);
  return out;
}

std::vector<StimulusLevel> pooledLevels(const std::vector<StimulusLevel>& rows, const PsychometricModel& model) {
  checkLevelRows(rows, model);
  auto levels = poolLevels(rows);
  if (levels.size() < 3) {
    throw InputError("levels", "a psychometric fit needs at least 3 stimulus levels with trials, got " +
                                   std::to_string(levels.size()));
  }
  return levels;
}

std::vector<StimulusLevel> stimulusLevels(const CsvTable& t, const PsychometricModel& model) {
  const std::size_t cs = t.column("stimulus"), ck = t.column("n_correct"), cn = t.column("n_total");
  auto where = [&](std::size_t r) { return t.source() + ":" + std::to_string(t.line(r)); };
  auto count = [&](std::size_t r, std::size_t c) {
    const double v = t.number(r, c);
    if (v < 0 || v != std::floor(v) || v > static_cast<double>(kMaxLevelTrials)) {
      throw InputError(where(r), "column '" + t.header()[c] + "': expected a count (an integer >= 0), got '" +
                                     t.text(r, c) + "'");
    }
    return static_cast<std::size_t>(v);
  };
  std::vector<StimulusLevel> rows;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    StimulusLevel l;
    l.stimulus = t.number(r, cs);
    l.n_correct = count(r, ck);
    l.n_total = count(r, cn);
    if (l.n_correct > l.n_total) {
      throw InputError(where(r), "column 'n_correct': " + t.text(r, ck) + " exceeds n_total " + t.text(r, cn));
    }
    if (usesLogStimulus(model.sigmoid) && !(l.stimulus > 0.0)) {
      throw InputError(where(r), "column 'stimulus': the " + toString(model.sigmoid) +
                                     " sigmoid works on ln x and needs a stimulus > 0, got '" + t.text(r, cs) + "'");
    }
    rows.push_back(l);
  }
  auto levels = poolLevels(rows);
  if (levels.size() < 3) {
    throw InputError(t.source(), "a psychometric fit needs at least 3 stimulus levels with trials, got " +
                                     std::to_string(levels.size()));
  }
  return levels;
}

std::vector<StimulusLevel> readStimulusLevels(const std::string& path, const PsychometricModel& model) {
  return stimulusLevels(CsvTable::read(path), model);
}

FitBounds fitBounds(const PsychometricModel& model, const std::vector<StimulusLevel>& levels) {
  if (levels.size() < 2) throw InputError("levels", "the fit's box needs at least 2 levels, got " + std::to_string(levels.size()));
  const bool log_s = usesLogStimulus(model.sigmoid);
  std::vector<double> s;
  for (const auto& l : levels) s.push_back(log_s ? std::log(l.stimulus) : l.stimulus);
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  if (s.size() < 2) throw InputError("levels", "the fit's box needs at least 2 distinct stimuli, got 1");
  const double spread = s.back() - s.front();
  double spacing = spread;
  for (std::size_t i = 1; i < s.size(); ++i) spacing = std::min(spacing, s[i] - s[i - 1]);
  // psignifit's width borders scale by the normal's C at alpha = 0.05 over this alpha's.
  const double c_factor = (normalQuantile(0.95) - normalQuantile(0.05)) /
                          (normalQuantile(1.0 - model.width_alpha) - normalQuantile(model.width_alpha));
  FitBounds b;
  b.threshold_lo = s.front() - 0.5 * spread;
  b.threshold_hi = s.back() + 0.5 * spread;
  b.width_lo = spacing;
  b.width_hi = 3.0 / c_factor * spread;
  return b;
}

double deviance(const PsychometricModel& model, const PsychometricParams& p, const std::vector<StimulusLevel>& levels) {
  return devianceWithCore(sigmoidCore(model), model, p, levels);
}

PsychometricParams fitMaximumLikelihood(const PsychometricModel& model, const std::vector<StimulusLevel>& levels,
                                        const FitBounds& bounds, const PsychometricParams* start) {
  Problem pr(model, levels, bounds);
  std::array<double, 4> x{};
  if (start) pr.pack(*start, x.data());
  else gridStart(pr, x.data());
  localSearch(pr, x.data());
  return pr.params(x.data());
}

std::string toString(IntervalKind kind) { return kind == IntervalKind::Profile ? "profile" : "bootstrap"; }

IntervalKind parseIntervalKind(const std::string& text, const std::string& field) {
  if (text == "profile") return IntervalKind::Profile;
  if (text == "bootstrap") return IntervalKind::Bootstrap;
  throw InputError(field, "expected profile or bootstrap, got " + showValue(text));
}

std::string toString(ParameterUnit unit) { return unit == ParameterUnit::LnStimulus ? "ln_stimulus" : "stimulus"; }

ParameterUnit parameterUnit(Sigmoid s) { return usesLogStimulus(s) ? ParameterUnit::LnStimulus : ParameterUnit::Stimulus; }

PsychometricParams PsychometricFit::params() const {
  PsychometricParams p;
  p.threshold = threshold;
  p.width = width;
  p.lapse = lapse;
  p.guess = guess;
  return p;
}

void checkFitOptions(const FitOptions& options) {
  if (!(options.ci_level > 0 && options.ci_level < 1)) {
    throw InputError("ci_level", "must lie in (0, 1), got " + showValue(options.ci_level));
  }
  if (!(options.jnd_pc > 0 && options.jnd_pc < 1)) throw InputError("jnd_pc", "must lie in (0, 1), got " + showValue(options.jnd_pc));
  if (options.bootstrap_samples < 0 || options.bootstrap_samples > kMaxBootstrapSamples) {
    throw InputError("bootstrap_samples", "must be in 0.." + std::to_string(kMaxBootstrapSamples) + ", got " +
                                              std::to_string(options.bootstrap_samples));
  }
  if (options.reference && !(*options.reference > 0 && std::isfinite(*options.reference))) {
    throw InputError("reference", "must be a finite stimulus > 0, got " + showValue(*options.reference));
  }
}

PsychometricFit fitPsychometric(const PsychometricModel& model, const std::vector<StimulusLevel>& levels,
                                const FitOptions& options) {
  checkModel(model);
  checkLevelRows(levels, model);
  {
    std::vector<double> stimuli;
    for (const auto& l : levels)
      if (l.n_total > 0) stimuli.push_back(l.stimulus);
    std::sort(stimuli.begin(), stimuli.end());
    const auto distinct = std::unique(stimuli.begin(), stimuli.end()) - stimuli.begin();
    if (distinct < 3) {
      throw InputError("levels", "a psychometric fit needs at least 3 stimulus levels with trials, got " +
                                     std::to_string(distinct));
    }
  }
  checkFitOptions(options);
  PsychometricFit fit;
  fit.model = model;
  fit.jnd_pc = options.jnd_pc;
  fit.parameter_unit = parameterUnit(model.sigmoid);
  const FitBounds bounds = fitBounds(model, levels);
  Problem pr(model, levels, bounds);
  std::array<double, 4> best{};
  gridStart(pr, best.data());
  const double f_best = localSearch(pr, best.data());
  const PsychometricParams ml = pr.params(best.data());
  fit.threshold = ml.threshold;
  fit.width = ml.width;
  fit.lapse = ml.lapse;
  fit.guess = guessOf(model, ml);
  fit.deviance = deviance(model, ml, levels);
  fit.jnd = psychometricInverse(model, ml, options.jnd_pc);
  for (const auto& l : levels) fit.levels.push_back({l.stimulus, l.n_correct, l.n_total, psychometric(model, ml, l.stimulus)});

  // Profile likelihood: the deviance rises by the chi2_1 quantile, the -ln L by half of it.
  const double chi2 = 2.0 * boost::math::gamma_p_inv(0.5, options.ci_level);
  const double cut = 0.5 * chi2;
  {
    const Interval u = profileInterval(pr, best, f_best, 0, cut), v = profileInterval(pr, best, f_best, 1, cut);
    fit.profile_ci.threshold = {pr.centre + pr.spread * u.lower, pr.centre + pr.spread * u.upper};
    fit.profile_ci.width = {pr.spread * v.lower, pr.spread * v.upper};
    fit.profile_ci.lapse = profileInterval(pr, best, f_best, 2, cut);
  }

  const int B = options.bootstrap_samples;
  fit.bootstrap_samples = B;
  Interval jnd_ci{kNotEstimated, kNotEstimated};
  if (B == 0) {
    fit.bootstrap_ci = {{kNotEstimated, kNotEstimated}, {kNotEstimated, kNotEstimated}, {kNotEstimated, kNotEstimated}};
    fit.guess_ci = {kNotEstimated, kNotEstimated};
    fit.gof_p = kNotEstimated;
  } else {
    // Parametric bootstrap: samples drawn from the fitted function at the observed levels and
    // trial counts, each refitted from the ML estimate (a warm start: no grid).
    std::vector<double> psi_hat(levels.size());
    for (std::size_t i = 0; i < levels.size(); ++i) psi_hat[i] = psychometric(pr.core, model, ml, levels[i].stimulus);
    std::mt19937_64 rng(options.seed);
    std::vector<double> m_b, w_b, l_b, g_b, j_b;
    std::size_t at_least_as_bad = 0;
    Problem boot = pr;
    std::vector<StimulusLevel> sample = levels;
    for (int b = 0; b < B; ++b) {
      for (std::size_t i = 0; i < levels.size(); ++i) {
        std::binomial_distribution<long long> draw(static_cast<long long>(levels[i].n_total), psi_hat[i]);
        sample[i].n_correct = static_cast<std::size_t>(draw(rng));
        boot.k[i] = static_cast<double>(sample[i].n_correct);
      }
      std::array<double, 4> x = best;
      localSearch(boot, x.data());
      const PsychometricParams p = boot.params(x.data());
      m_b.push_back(p.threshold);
      w_b.push_back(p.width);
      l_b.push_back(p.lapse);
      g_b.push_back(guessOf(model, p));
      j_b.push_back(psychometricInverse(pr.core, model, p, options.jnd_pc));
      if (devianceWithCore(pr.core, model, p, sample) >= fit.deviance) ++at_least_as_bad;
    }
    const std::size_t needed = static_cast<std::size_t>(B) / 2 + 1;
    fit.bootstrap_ci.threshold = percentile(m_b, options.ci_level, needed);
    fit.bootstrap_ci.width = percentile(w_b, options.ci_level, needed);
    fit.bootstrap_ci.lapse = percentile(l_b, options.ci_level, needed);
    fit.guess_ci = percentile(g_b, options.ci_level, needed);
    jnd_ci = percentile(j_b, options.ci_level, needed);
    fit.gof_p = (1.0 + static_cast<double>(at_least_as_bad)) / (B + 1.0);
  }
  fit.ci95 = options.intervals == IntervalKind::Profile ? fit.profile_ci : fit.bootstrap_ci;
  // The same numbers in the stimulus unit: F is monotone in s = ln x, so e^ maps the interval.
  const bool log_s = fit.parameter_unit == ParameterUnit::LnStimulus;
  auto asStimulus = [log_s](double s) { return log_s ? std::exp(s) : s; };
  fit.threshold_stimulus = asStimulus(fit.threshold);
  fit.threshold_stimulus_ci95 = {asStimulus(fit.ci95.threshold.lower), asStimulus(fit.ci95.threshold.upper)};
  fit.jnd_stimulus = fit.jnd;
  fit.jnd_stimulus_ci95 = jnd_ci;
  if (options.reference) fit.weber_fraction = fit.jnd / *options.reference;
  return fit;
}

}  // namespace bioaware::psychophysics
