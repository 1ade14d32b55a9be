// Transformed up-down staircases and QUEST: the stimulus rules and their threshold estimates.
#include "bioaware/psychophysics/adaptive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bioaware/core/error.hpp"

namespace bioaware::psychophysics {
namespace {
constexpr double kNoThreshold = std::numeric_limits<double>::quiet_NaN();
}

Staircase::Staircase(StaircaseConfig config) : c_(std::move(config)), x_(c_.start) {
  if (c_.down < 1) throw InputError("down", "must be >= 1, got " + std::to_string(c_.down));
  if (c_.steps.empty()) throw InputError("steps", "needs at least one step size");
  for (std::size_t i = 0; i < c_.steps.size(); ++i) {
    if (!(c_.steps[i] > 0 && std::isfinite(c_.steps[i]))) {
      throw InputError("steps[" + std::to_string(i) + "]", "must be a finite step > 0, got " + showValue(c_.steps[i]));
    }
  }
  if (!std::isfinite(c_.min) || !std::isfinite(c_.max) || !(c_.min < c_.max)) {
    throw InputError("min", "must be finite and below max = " + showValue(c_.max) + ", got " + showValue(c_.min));
  }
  if (c_.log_steps && !(c_.min > 0)) throw InputError("min", "must be > 0 with log steps, got " + showValue(c_.min));
  if (!std::isfinite(c_.start)) throw InputError("start", "must be finite, got " + showValue(c_.start));
  if (c_.stop_reversals < 1) throw InputError("stop_reversals", "must be >= 1, got " + std::to_string(c_.stop_reversals));
  if (c_.max_trials < 1) throw InputError("max_trials", "must be >= 1, got " + std::to_string(c_.max_trials));
  if (c_.estimate_reversals < 1) {
    throw InputError("estimate_reversals", "must be >= 1, got " + std::to_string(c_.estimate_reversals));
  }
  x_ = std::clamp(c_.start, c_.min, c_.max);
}

std::string Staircase::name() const { return "staircase-1u" + std::to_string(c_.down) + "d"; }

double Staircase::targetProbability() const { return std::pow(0.5, 1.0 / c_.down); }

void Staircase::update(double stimulus, bool correct) {
  if (!std::isfinite(stimulus) || (c_.log_steps && !(stimulus > 0))) {
    throw InputError("stimulus", std::string("must be finite") + (c_.log_steps ? " and > 0" : "") + ", got " +
                                     showValue(stimulus));
  }
  x_ = stimulus;
  ++trials_;
  int step = 0;
  if (correct) {
    if (++run_ >= c_.down) {
      step = -1;
      run_ = 0;
    }
  } else {
    step = +1;
    run_ = 0;
  }
  if (step == 0) return;
  if (direction_ != 0 && step != direction_) reversals_.push_back(x_);  // the turning stimulus
  direction_ = step;
  const double size = c_.steps[std::min(reversals_.size(), c_.steps.size() - 1)];
  x_ = c_.log_steps ? x_ * std::pow(10.0, step * size) : x_ + step * size;
  x_ = std::clamp(x_, c_.min, c_.max);
}

bool Staircase::finished() const {
  return static_cast<int>(reversals_.size()) >= c_.stop_reversals || trials_ >= c_.max_trials;
}

double Staircase::threshold() const {
  if (reversals_.empty()) return kNoThreshold;
  const std::size_t n = std::min<std::size_t>(reversals_.size(), static_cast<std::size_t>(c_.estimate_reversals));
  double sum = 0.0;
  for (std::size_t i = reversals_.size() - n; i < reversals_.size(); ++i) sum += c_.log_steps ? std::log(reversals_[i]) : reversals_[i];
  return c_.log_steps ? std::exp(sum / n) : sum / n;
}

ProcedureSummary Staircase::summary() const {
  ProcedureSummary s;
  s.procedure = name();
  s.trials = trials_;
  s.reversals = reversals_;
  s.threshold = threshold();
  s.target_p = targetProbability();
  s.finished = finished();
  return s;
}

Quest::Quest(QuestConfig config) : c_(config) {
  if (!std::isfinite(c_.t_guess)) throw InputError("t_guess", "must be finite, got " + showValue(c_.t_guess));
  if (!(c_.t_guess_sd > 0 && std::isfinite(c_.t_guess_sd))) {
    throw InputError("t_guess_sd", "must be finite and > 0, got " + showValue(c_.t_guess_sd));
  }
  if (!(c_.grain > 0 && std::isfinite(c_.grain))) throw InputError("grain", "must be finite and > 0, got " + showValue(c_.grain));
  if (!(c_.range > c_.grain && std::isfinite(c_.range)) || c_.range / c_.grain > kMaxQuestGrid) {
    throw InputError("range", "must exceed grain " + showValue(c_.grain) + " by at most " + std::to_string(kMaxQuestGrid) +
                                  " grid steps, got " + showValue(c_.range));
  }
  if (!(c_.gamma >= 0 && c_.gamma < 1)) throw InputError("gamma", "must lie in [0, 1), got " + showValue(c_.gamma));
  if (!(c_.delta >= 0 && c_.delta < 1)) throw InputError("delta", "must lie in [0, 1), got " + showValue(c_.delta));
  if (!(c_.beta > 0 && std::isfinite(c_.beta))) throw InputError("beta", "must be finite and > 0, got " + showValue(c_.beta));
  if (!(c_.min > 0 && c_.min < c_.max && std::isfinite(c_.max))) {
    throw InputError("min", "must satisfy 0 < min < max = " + showValue(c_.max) + ", got " + showValue(c_.min));
  }
  if (c_.trials < 1) throw InputError("trials", "must be >= 1, got " + std::to_string(c_.trials));
  // P(x - T + eps) = p_threshold at x = T: eps from the Weibull in closed form.
  const double f = (c_.p_threshold - c_.delta * c_.gamma) / (1.0 - c_.delta);
  const double inner = (1.0 - f) / (1.0 - c_.gamma);
  if (!(inner > 0 && inner < 1)) {
    throw InputError("p_threshold", "must lie strictly between the function's floor gamma = " + showValue(c_.gamma) +
                                        " and ceiling 1 - delta (1 - gamma) = " +
                                        showValue(1.0 - c_.delta + c_.delta * c_.gamma) + ", got " + showValue(c_.p_threshold));
  }
  eps_ = std::log10(-std::log(inner)) / c_.beta;
  const int n = static_cast<int>(std::lround(c_.range / c_.grain));
  for (int i = 0; i <= n; ++i) {
    const double t = c_.t_guess + (i - n / 2) * c_.grain;
    t_.push_back(t);
    const double z = (t - c_.t_guess) / c_.t_guess_sd;
    log_posterior_.push_back(-0.5 * z * z);  // Gaussian prior (Watson & Pelli 1983, eq. 8)
  }
}

double Quest::probabilityCorrect(double log10_x, double t) const {
  return c_.delta * c_.gamma +
         (1.0 - c_.delta) * (1.0 - (1.0 - c_.gamma) * std::exp(-std::pow(10.0, c_.beta * (log10_x - t + eps_))));
}

void Quest::update(double stimulus, bool correct) {
  if (!(stimulus > 0 && std::isfinite(stimulus))) throw InputError("stimulus", "must be finite and > 0, got " + showValue(stimulus));
  const double lx = std::log10(stimulus);
  for (std::size_t i = 0; i < t_.size(); ++i) {
    const double p = probabilityCorrect(lx, t_[i]);
    log_posterior_[i] += std::log(std::max(correct ? p : 1.0 - p, 1e-300));  // Bayes (W&P eq. 5)
  }
  ++trials_;
}

double Quest::mean() const {
  const double top = *std::max_element(log_posterior_.begin(), log_posterior_.end());
  double w = 0, s = 0;
  for (std::size_t i = 0; i < t_.size(); ++i) {
    const double p = std::exp(log_posterior_[i] - top);
    w += p;
    s += p * t_[i];
  }
  return s / w;
}

double Quest::sd() const {
  const double top = *std::max_element(log_posterior_.begin(), log_posterior_.end()), mu = mean();
  double w = 0, s = 0;
  for (std::size_t i = 0; i < t_.size(); ++i) {
    const double p = std::exp(log_posterior_[i] - top);
    w += p;
    s += p * (t_[i] - mu) * (t_[i] - mu);
  }
  return std::sqrt(s / w);
}

double Quest::mode() const {
  return t_[static_cast<std::size_t>(std::max_element(log_posterior_.begin(), log_posterior_.end()) - log_posterior_.begin())];
}

double Quest::next() const {
  return std::clamp(std::pow(10.0, c_.place_at_mode ? mode() : mean()), c_.min, c_.max);
}

ProcedureSummary Quest::summary() const {
  // 95 % credible interval of T from the posterior's cumulative distribution.
  const double top = *std::max_element(log_posterior_.begin(), log_posterior_.end());
  std::vector<double> cdf(t_.size());
  double acc = 0;
  for (std::size_t i = 0; i < t_.size(); ++i) cdf[i] = acc += std::exp(log_posterior_[i] - top);
  auto q = [&](double p) {
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), p * acc);
    return t_[static_cast<std::size_t>(std::min<std::ptrdiff_t>(it - cdf.begin(), static_cast<std::ptrdiff_t>(t_.size()) - 1))];
  };
  ProcedureSummary s;
  s.procedure = name();
  s.trials = trials_;
  s.threshold = std::pow(10.0, mean());
  s.log10_threshold_mean = mean();
  s.log10_threshold_sd = sd();
  s.threshold_ci95 = Interval{std::pow(10.0, q(0.025)), std::pow(10.0, q(0.975))};
  s.target_p = c_.p_threshold;
  s.finished = finished();
  return s;
}

std::unique_ptr<AdaptiveProcedure> makeProcedure(const std::string& name, const std::string& field) {
  if (name == "staircase-1u2d" || name == "staircase-1u3d") {
    StaircaseConfig c;
    c.down = name == "staircase-1u2d" ? 2 : 3;
    return std::make_unique<Staircase>(c);
  }
  if (name == "quest") return std::make_unique<Quest>(QuestConfig{});
  throw InputError(field, "expected staircase-1u2d|staircase-1u3d|quest, got " + showValue(name));
}

}  // namespace bioaware::psychophysics
