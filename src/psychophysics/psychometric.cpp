// psignifit 4's sigmoids in the threshold/width parameterisation, their inverses, and the
// parsing of sigmoid and experiment names.
#include "bioaware/psychophysics/psychometric.hpp"

#include <cmath>
#include <limits>

#include "bioaware/core/error.hpp"
#include "bioaware/psychophysics/intervals.hpp"

namespace bioaware::psychophysics {
namespace {

struct SigmoidName {
  Sigmoid sigmoid;
  const char* name;
};
constexpr SigmoidName kSigmoids[] = {
    {Sigmoid::norm, "norm"},       {Sigmoid::logistic, "logistic"}, {Sigmoid::gumbel, "gumbel"},
    {Sigmoid::rgumbel, "rgumbel"}, {Sigmoid::tdist, "tdist"},       {Sigmoid::weibull, "weibull"},
    {Sigmoid::logn, "logn"},
};

/// The sigmoid whose G a log-stimulus sigmoid applies to ln x.
Sigmoid linearCore(Sigmoid s) {
  if (s == Sigmoid::weibull) return Sigmoid::gumbel;
  if (s == Sigmoid::logn) return Sigmoid::norm;
  return s;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

Sigmoid parseSigmoid(const std::string& text, const std::string& option) {
  for (const auto& s : kSigmoids)
    if (text == s.name) return s.sigmoid;
  throw InputError(option, "expected weibull|logistic|norm|gumbel|rgumbel|logn|tdist, got " + showValue(text));
}

std::string sigmoidName(Sigmoid s) {
  for (const auto& n : kSigmoids)
    if (n.sigmoid == s) return n.name;
  return "?";
}

void parseExperiment(const std::string& text, const std::string& option, PsychometricModel& model) {
  if (text == "2afc") {
    model.experiment = ExperimentType::nafc;
    model.alternatives = 2;
  } else if (text == "yesno") {
    model.experiment = ExperimentType::yesno;
  } else if (text == "equal-asymptote") {
    model.experiment = ExperimentType::equal_asymptote;
  } else if (text.rfind("nafc:", 0) == 0) {
    const std::string digits = text.substr(5);
    const bool ok = !digits.empty() && digits.size() <= 3 && digits.find_first_not_of("0123456789") == std::string::npos;
    const int n = ok ? std::stoi(digits) : 0;
    if (n < 2) throw InputError(option, "nafc:N needs an integer N in 2..999, got " + showValue(text));
    model.experiment = ExperimentType::nafc;
    model.alternatives = n;
  } else {
    throw InputError(option, "expected 2afc|nafc:N|yesno|equal-asymptote, got " + showValue(text));
  }
}

std::string experimentName(const PsychometricModel& model) {
  switch (model.experiment) {
    case ExperimentType::nafc:
      return model.alternatives == 2 ? "2afc" : "nafc:" + std::to_string(model.alternatives);
    case ExperimentType::yesno:
      return "yesno";
    case ExperimentType::equal_asymptote:
      return "equal-asymptote";
  }
  return "?";
}

bool usesLogStimulus(Sigmoid s) { return s == Sigmoid::weibull || s == Sigmoid::logn; }

double guessOf(const PsychometricModel& model, const PsychometricParams& p) {
  switch (model.experiment) {
    case ExperimentType::nafc:
      return 1.0 / model.alternatives;
    case ExperimentType::yesno:
      return p.guess;
    case ExperimentType::equal_asymptote:
      return p.lapse;
  }
  return kNaN;
}

double coreCdf(Sigmoid s, double z) {
  switch (linearCore(s)) {
    case Sigmoid::norm:
      return 0.5 * std::erfc(-z / std::sqrt(2.0));
    case Sigmoid::logistic:
      return 1.0 / (1.0 + std::exp(-z));
    case Sigmoid::gumbel:
      return -std::expm1(-std::exp(z));
    case Sigmoid::rgumbel:
      return std::exp(-std::exp(z));
    case Sigmoid::tdist:
      return 0.5 + std::atan(z) / M_PI;
    default:
      return kNaN;
  }
}

double coreDensity(Sigmoid s, double z) {
  switch (linearCore(s)) {
    case Sigmoid::norm:
      return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
    case Sigmoid::logistic: {
      const double e = std::exp(-std::abs(z));
      return e / ((1.0 + e) * (1.0 + e));
    }
    case Sigmoid::gumbel:
      return z > 700.0 ? 0.0 : std::exp(z - std::exp(z));
    case Sigmoid::rgumbel:
      return z > 700.0 ? 0.0 : -std::exp(z - std::exp(z));
    case Sigmoid::tdist:
      return 1.0 / (M_PI * (1.0 + z * z));
    default:
      return kNaN;
  }
}

double coreQuantile(Sigmoid s, double p) {
  switch (linearCore(s)) {
    case Sigmoid::norm:
      return normalQuantile(p);
    case Sigmoid::logistic:
      return std::log(p / (1.0 - p));
    case Sigmoid::gumbel:
      return std::log(-std::log1p(-p));
    case Sigmoid::rgumbel:
      return std::log(-std::log(p));
    case Sigmoid::tdist:
      return std::tan(M_PI * (p - 0.5));
    default:
      return kNaN;
  }
}

SigmoidCore sigmoidCore(const PsychometricModel& model) {
  SigmoidCore c;
  c.sigmoid = linearCore(model.sigmoid);
  c.log_stimulus = usesLogStimulus(model.sigmoid);
  // The width between F = alpha and F = 1 - alpha is w: C = G^-1(1 - alpha) - G^-1(alpha)
  // (negative for rgumbel, whose G falls), and F(m) = threshold_pc: z0 = G^-1(threshold_pc).
  c.C = coreQuantile(c.sigmoid, 1.0 - model.width_alpha) - coreQuantile(c.sigmoid, model.width_alpha);
  c.z0 = coreQuantile(c.sigmoid, model.threshold_pc);
  return c;
}

double sigmoidF(const PsychometricModel& model, double x, double threshold, double width) {
  const SigmoidCore c = sigmoidCore(model);
  if (c.log_stimulus && !(x > 0.0)) return 0.0;
  const double s = c.log_stimulus ? std::log(x) : x;
  return coreCdf(c.sigmoid, c.C * (s - threshold) / width + c.z0);
}

double psychometric(const PsychometricModel& model, const PsychometricParams& p, double x) {
  const double gamma = guessOf(model, p);
  return gamma + (1.0 - p.lapse - gamma) * sigmoidF(model, x, p.threshold, p.width);
}

double psychometricInverse(const PsychometricModel& model, const PsychometricParams& p, double pc) {
  const double gamma = guessOf(model, p);
  const double F = (pc - gamma) / (1.0 - p.lapse - gamma);
  if (!(F > 0.0 && F < 1.0)) return kNaN;
  const SigmoidCore c = sigmoidCore(model);
  const double s = p.threshold + (coreQuantile(c.sigmoid, F) - c.z0) * p.width / c.C;
  return c.log_stimulus ? std::exp(s) : s;
}

}  // namespace bioaware::psychophysics
