// The psychometric function in psignifit 4's parameterisation (Schütt et al. 2016):
// Psi(x) = gamma + (1 - lambda - gamma) F(x; m, w), threshold m and width w, every sigmoid.
#pragma once

#include <string>

namespace bioaware::psychophysics {

/// The sigmoids of psignifit 4's getSigmoidHandle. `weibull` and `logn` are `gumbel` and
/// `norm` applied to ln x: their threshold and width are in ln x.
enum class Sigmoid { Norm, Logistic, Gumbel, ReverseGumbel, TDist, Weibull, LogNormal };

/// The experiment fixes or frees the guess rate gamma (the lower asymptote).
enum class ExperimentType {
  Nafc,             ///< gamma = 1/N (2AFC: N = 2)
  YesNo,            ///< gamma free in [0, 0.5]
  EqualAsymptote,  ///< gamma = lambda
};

struct PsychometricModel {
  Sigmoid sigmoid = Sigmoid::Weibull;
  ExperimentType experiment = ExperimentType::Nafc;
  int alternatives = 2;        ///< N of nAFC (>= 2)
  double threshold_pc = 0.5;   ///< F(m) = threshold_pc, in (0, 1)
  double width_alpha = 0.05;   ///< w = F^-1(1 - alpha) - F^-1(alpha)
};

/// The parameters: threshold m, width w > 0, lapse lambda, guess gamma (fixed by the
/// experiment type for nafc and equal_asymptote; `guessOf` gives the effective value).
struct PsychometricParams {
  double threshold = 0.0;
  double width = 1.0;
  double lapse = 0.0;
  double guess = 0.0;
};

/// "norm" | "logistic" | "gumbel" | "rgumbel" | "tdist" | "weibull" | "logn"; InputError(field, ..) else.
Sigmoid parseSigmoid(const std::string& text, const std::string& field);
/// The sigmoid's word, as `--sigmoid` takes it (psignifit's names: "rgumbel", "logn").
std::string toString(Sigmoid s);
/// "2afc" | "nafc:N" (N in 2..999) | "yesno" | "equal-asymptote" into `model`; InputError(field, ..) else.
void parseExperiment(const std::string& text, const std::string& field, PsychometricModel& model);
/// The experiment type's word: "nafc", "yesno", "equal-asymptote" (`--experiment`'s words).
std::string toString(ExperimentType e);
/// The model's experiment as `--experiment` takes it: "2afc", "nafc:4", "yesno", "equal-asymptote".
std::string experimentName(const PsychometricModel& model);

/// InputError naming the field of a model outside its domain: `alternatives` (2..999 for
/// nafc), `threshold_pc` (0 < pc < 1), `width_alpha` (0 < alpha < 0.5).
void checkModel(const PsychometricModel& model);

/// True for weibull and logn (stimuli must be > 0, m and w in ln x).
bool usesLogStimulus(Sigmoid s);

/// The guess rate the experiment implies: 1/N for nafc, lambda for equal_asymptote, p.guess for yesno.
double guessOf(const PsychometricModel& model, const PsychometricParams& p);

/// The sigmoid's core: F = G(z), z = C (s - m)/w + z0, s = x or ln x. G is the standard
/// cdf of each sigmoid (normal, logistic, 1 - exp(-e^z), exp(-e^z), Cauchy), C its width
/// constant and z0 = G^-1(threshold_pc).
struct SigmoidCore {
  Sigmoid sigmoid = Sigmoid::Norm;
  double C = 1.0;   ///< width constant
  double z0 = 0.0;  ///< G^-1(threshold_pc)
  bool log_stimulus = false;
};
SigmoidCore sigmoidCore(const PsychometricModel& model);
/// G(z) and its derivative dG/dz.
double coreCdf(Sigmoid s, double z);
double coreDensity(Sigmoid s, double z);
/// G(z) and dG/dz at once, each bit for bit what coreCdf and coreDensity give; an exponential
/// both need is computed once (the likelihood's inner loop of every fit and bootstrap refit).
void coreCdfAndDensity(Sigmoid s, double z, double& cdf, double& density);
/// G^-1(p), 0 < p < 1.
double coreQuantile(Sigmoid s, double p);

/// F(x; m, w) (0 for x <= 0 with a log-stimulus sigmoid).
double sigmoidF(const PsychometricModel& model, double x, double threshold, double width);
/// Psi(x) = gamma + (1 - lambda - gamma) F(x).
double psychometric(const PsychometricModel& model, const PsychometricParams& p, double x);
/// The stimulus x with Psi(x) = pc; NaN when pc is not strictly between gamma and 1 - lambda.
double psychometricInverse(const PsychometricModel& model, const PsychometricParams& p, double pc);
/// The same three with the model's core computed once (`core` = sigmoidCore(model)): the
/// values bit for bit, without its three quantiles per call (a fit's bootstrap calls them per
/// refit).
double sigmoidF(const SigmoidCore& core, double x, double threshold, double width);
double psychometric(const SigmoidCore& core, const PsychometricModel& model, const PsychometricParams& p, double x);
double psychometricInverse(const SigmoidCore& core, const PsychometricModel& model, const PsychometricParams& p,
                           double pc);

}  // namespace bioaware::psychophysics
