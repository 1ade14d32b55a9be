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
    {Sigmoid::Norm, "norm"},       {Sigmoid::Logistic, "logistic"}, {Sigmoid::Gumbel, "gumbel"},
    {Sigmoid::ReverseGumbel, "rgumbel"}, {Sigmoid::TDist, "tdist"},       {Sigmoid::Weibull, "weibull"},
    {Sigmoid::LogNormal, "logn"},
};

/// The sigmoid whose G a log-stimulus sigmoid applies to ln x.
Sigmoid linearCore(Sigmoid s) {
  if (s == Sigmoid::Weibull) return Sigmoid::Gumbel;
  if (s == Sigmoid::LogNormal) return Sigmoid::Norm;
  return s;
}

constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

}  // namespace

Sigmoid parseSigmoid(const std::string& text, const std::string& field) {
  for (const auto& s : kSigmoids)
    if (text == s.name) return s.sigmoid;
  throw InputError(field, "expected weibull|logistic|norm|gumbel|rgumbel|logn|tdist, got " + showValue(text));
}

std::string toString(Sigmoid s) {
  for (const auto& n : kSigmoids)
    if (n.sigmoid == s) return n.name;
  return "?";
}

void parseExperiment(const std::string& text, const std::string& field, PsychometricModel& model) {
  if (text == "2afc") {
    model.experiment = ExperimentType::Nafc;
    model.alternatives = 2;
  } else if (text == "yesno") {
    model.experiment = ExperimentType::YesNo;
  } else if (text == "equal-asymptote") {
    model.experiment = ExperimentType::EqualAsymptote;
  } else if (text.rfind("nafc:", 0) == 0) {
    const std::string digits = text.substr(5);
    const bool ok = !digits.empty() && digits.size() <= 3 && digits.find_first_not_of("0123456789") == std::string::npos;
    const int n = ok ? std::stoi(digits) : 0;
    if (n < 2) throw InputError(field, "nafc:N needs an integer N in 2..999, got " + showValue(text));
    model.experiment = ExperimentType::Nafc;
    model.alternatives = n;
  } else {
    throw InputError(field, "expected 2afc|nafc:N|yesno|equal-asymptote, got " + showValue(text));
  }
}

std::string toString(ExperimentType e) {
  switch (e) {
    case ExperimentType::Nafc:
      return "nafc";
    case ExperimentType::YesNo:
      return "yesno";
    case ExperimentType::EqualAsymptote:
      return "equal-asymptote";
  }
  return "?";
}

std::string experimentName(const PsychometricModel& model) {
  switch (model.experiment) {
    case ExperimentType::Nafc:
      return model.alternatives == 2 ? "2afc" : "nafc:" + std::to_string(model.alternatives);
    case ExperimentType::YesNo:
      return "yesno";
    case ExperimentType::EqualAsymptote:
      return "equal-asymptote";
  }
  return "?";
}

void checkModel(const PsychometricModel& model) {
  if (model.experiment == ExperimentType::Nafc && !(model.alternatives >= 2 && model.alternatives <= 999)) {
    throw InputError("alternatives", "nafc needs 2..999 alternatives, got " + std::to_string(model.alternatives));
  }
  if (!(model.threshold_pc > 0.0 && model.threshold_pc < 1.0)) {
    throw InputError("threshold_pc", "must lie in (0, 1), got " + showValue(model.threshold_pc));
  }
  if (!(model.width_alpha > 0.0 && model.width_alpha < 0.5)) {
    throw InputError("width_alpha", "must lie in (0, 0.5), got " + showValue(model.width_alpha));
  }
}

bool usesLogStimulus(Sigmoid s) { return s == Sigmoid::Weibull || s == Sigmoid::LogNormal; }

double guessOf(const PsychometricModel& model, const PsychometricParams& p) {
  switch (model.experiment) {
    case ExperimentType::Nafc:
      return 1.0 / model.alternatives;
    case ExperimentType::YesNo:
      return p.guess;
    case ExperimentType::EqualAsymptote:
      return p.lapse;
  }
  return kUndefined;
}

double coreCdf(Sigmoid s, double z) {
  switch (linearCore(s)) {
    case Sigmoid::Norm:
      return 0.5 * std::erfc(-z / std::sqrt(2.0));
    case Sigmoid::Logistic:
      return 1.0 / (1.0 + std::exp(-z));
    case Sigmoid::Gumbel:
      return -std::expm1(-std::exp(z));
    case Sigmoid::ReverseGumbel:
      return std::exp(-std::exp(z));
    case Sigmoid::TDist:
      return 0.5 + std::atan(z) / M_PI;
    default:
      return kUndefined;
  }
}

double coreDensity(Sigmoid s, double z) {
  switch (linearCore(s)) {
    case Sigmoid::Norm:
      return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
    case Sigmoid::Logistic: {
      const double e = std::exp(-std::abs(z));
      return e / ((1.0 + e) * (1.0 + e));
    }
    case Sigmoid::Gumbel:
      return z > 700.0 ? 0.0 : std::exp(z - std::exp(z));
    case Sigmoid::ReverseGumbel:
      return z > 700.0 ? 0.0 : -std::exp(z - std::exp(z));
    case Sigmoid::TDist:
      return 1.0 / (M_PI * (1.0 + z * z));
    default:
      return kUndefined;
  }
}

void coreCdfAndDensity(Sigmoid s, double z, double& cdf, double& density) {
  switch (linearCore(s)) {
    case Sigmoid::Gumbel: {
      const double e = std::exp(z);  // coreCdf's and coreDensity's exp(z)
      cdf = -std::expm1(-e);
      density = z > 700.0 ? 0.0 : std::exp(z - e);
      return;
    }
    case Sigmoid::ReverseGumbel: {
      const double e = std::exp(z);
      cdf = std::exp(-e);
      density = z > 700.0 ? 0.0 : -std::exp(z - e);
      return;
    }
    case Sigmoid::Logistic:
      if (z >= 0.0) {  // exp(-z) = exp(-|z|): one exponential for both
        const double e = std::exp(-z);
        cdf = 1.0 / (1.0 + e);
        density = e / ((1.0 + e) * (1.0 + e));
        return;
      }
      break;
    default:
      break;
  }
  cdf = coreCdf(s, z);
  density = coreDensity(s, z);
}

double coreQuantile(Sigmoid s, double p) {
  switch (linearCore(s)) {
    case Sigmoid::Norm:
      return normalQuantile(p);
    case Sigmoid::Logistic:
      return std::log(p / (1.0 - p));
    case Sigmoid::Gumbel:
      return std::log(-std::log1p(-p));
    case Sigmoid::ReverseGumbel:
      return std::log(-std::log(p));
    case Sigmoid::TDist:
      return std::tan(M_PI * (p - 0.5));
    default:
      return kUndefined;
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

double sigmoidF(const SigmoidCore& c, double x, double threshold, double width) {
  if (c.log_stimulus && !(x > 0.0)) return 0.0;
  const double s = c.log_stimulus ? std::log(x) : x;
  return coreCdf(c.sigmoid, c.C * (s - threshold) / width + c.z0);
}

double sigmoidF(const PsychometricModel& model, double x, double threshold, double width) {
  return sigmoidF(sigmoidCore(model), x, threshold, width);
}

double psychometric(const SigmoidCore& core, const PsychometricModel& model, const PsychometricParams& p, double x) {
  const double gamma = guessOf(model, p);
  return gamma + (1.0 - p.lapse - gamma) * sigmoidF(core, x, p.threshold, p.width);
}

double psychometric(const PsychometricModel& model, const PsychometricParams& p, double x) {
  return psychometric(sigmoidCore(model), model, p, x);
}

double psychometricInverse(const SigmoidCore& c, const PsychometricModel& model, const PsychometricParams& p,
                           double pc) {
  const double gamma = guessOf(model, p);
  const double F = (pc - gamma) / (1.0 - p.lapse - gamma);
  if (!(F > 0.0 && F < 1.0)) return kUndefined;
  const double s = p.threshold + (coreQuantile(c.sigmoid, F) - c.z0) * p.width / c.C;
  return c.log_stimulus ? std::exp(s) : s;
}

double psychometricInverse(const PsychometricModel& model, const PsychometricParams& p, double pc) {
  return psychometricInverse(sigmoidCore(model), model, p, pc);
}

}  // namespace bioaware::psychophysics
