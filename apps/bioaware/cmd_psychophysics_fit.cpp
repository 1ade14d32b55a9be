// `bioaware psychophysics fit`: a psychometric function fitted to stimulus,n_correct,n_total;
// `bioaware psychophysics ci`: one binomial interval by any of the common methods.
#include <memory>

#include "args.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/psychophysics/json.hpp"
#include "commands.hpp"

namespace bioaware::cli {

namespace psy = bioaware::psychophysics;

void addPsychophysicsFit(CLI::App& cmd) {
  struct FitOptions {
    std::string data, sigmoid = "weibull", experiment = "2afc", intervals = "profile";
    psy::PsychometricModel model;
    psy::FitOptions fit;
    double reference = 0.0;
    bool json = false;
  };
  auto fo = std::make_shared<FitOptions>();
  auto* fit = cmd.add_subcommand(
      "fit", "Psychometric function fit (psignifit 4's parameterisation): ML by grid + NLopt, deviance,\n"
             "95% intervals of threshold, width and lapse by profile likelihood (or bootstrap percentiles),\n"
             "the parametric bootstrap's goodness-of-fit p, the JND. threshold and width are in\n"
             "parameter_unit (ln of the stimulus for weibull and logn, the stimulus's own unit otherwise);\n"
             "threshold_stimulus and the JND are stimuli");
  fit->add_option("--data", fo->data,
                  "CSV with columns stimulus (any unit; > 0 for weibull and logn),n_correct,n_total (integer\n"
                  "counts 0 <= n_correct <= n_total <= 10^12); rows of one stimulus are pooled, >= 3 levels")
      ->required();
  fit->add_option("--sigmoid", fo->sigmoid, "weibull|logistic|norm|gumbel|rgumbel|logn|tdist")->capture_default_str();
  fit->add_option("--experiment", fo->experiment,
                  "2afc|nafc:N (N in 2..999 alternatives: guess 1/N)|yesno (guess fitted)|equal-asymptote")
      ->capture_default_str();
  fit->add_option("--threshold-pc", fo->model.threshold_pc, "F(threshold) = this, in (0, 1) (psignifit's threshPC)")
      ->capture_default_str();
  fit->add_option("--jnd-pc", fo->fit.jnd_pc, "performance level of the JND, in (0, 1): Psi(jnd) = this")
      ->capture_default_str();
  fit->add_option("--bootstrap", fo->fit.bootstrap_samples, "parametric bootstrap samples, 0..100000 (0: none)")
      ->capture_default_str();
  fit->add_option("--intervals", fo->intervals, "ci95 by profile (likelihood) | bootstrap (percentiles)")
      ->capture_default_str();
  fit->add_option("--seed", fo->fit.seed, "seed of the bootstrap, 0..2^64-1")->capture_default_str();
  auto* reference = fit->add_option("--reference", fo->reference,
                                    "reference stimulus (> 0, the unit of --data's stimulus): adds weber_fraction =\n"
                                    "jnd / reference");
  fit->add_flag("--json", fo->json, "Print one JSON object");
  fit->callback([fo, reference] {
    psy::PsychometricModel model = fo->model;
    psy::FitOptions options = fo->fit;
    model.sigmoid = psy::parseSigmoid(fo->sigmoid, "--sigmoid");
    psy::parseExperiment(fo->experiment, "--experiment", model);
    options.intervals = psy::parseIntervalKind(fo->intervals, "--intervals");
    if (reference->count() > 0) options.reference = fo->reference;
    const auto result = asOptions({{"--threshold-pc", "threshold_pc"},
                                   {"--jnd-pc", "jnd_pc"},
                                   {"--bootstrap", "bootstrap_samples"},
                                   {"--reference", "reference"}},
                                  [&] {
                                    // The options before the file: a bad value is named even
                                    // when the file is missing too.
                                    psy::checkModel(model);
                                    psy::checkFitOptions(options);
                                    return psy::fitPsychometric(model, psy::readStimulusLevels(fo->data, model), options);
                                  });
    emit(psy::toJson(result), fo->json);
  });

  struct CiOptions {
    long long successes = -1, trials = -1;
    double level = 0.95;
    std::string method = "wilson";
    bool json = false;
  };
  auto co = std::make_shared<CiOptions>();
  auto* ci = cmd.add_subcommand(
      "ci", "Confidence interval [lower, upper] of a binomial proportion K/N (no unit, inside [0, 1]), R's\n"
            "conventions (cards, prop.test, binom.test); Wilson with the exact z");
  ci->add_option("--successes", co->successes, "K: the successes, an integer in 0..N")->required();
  ci->add_option("--trials", co->trials, "N: the trials, an integer in 1..10^15")->required();
  ci->add_option("--level", co->level, "confidence level, in (0, 1)")->capture_default_str();
  ci->add_option("--method", co->method, "wald|wald-cc|wilson|wilson-cc|agresti-coull|clopper-pearson|jeffreys")
      ->capture_default_str();
  ci->add_flag("--json", co->json, "Print one JSON object");
  ci->callback([co] {
    const auto method = psy::parseIntervalMethod(co->method, "--method");
    // The counts are unsigned in the library: a negative one is refused here, by its option.
    if (co->trials < 1) throw InputError("--trials", "must be >= 1, got " + showValue(co->trials));
    if (co->successes < 0) throw InputError("--successes", "must be >= 0, got " + showValue(co->successes));
    const auto i = asOptions({{"--successes", "successes"}, {"--trials", "trials"}, {"--level", "level"}}, [&] {
      return psy::binomialInterval(static_cast<std::size_t>(co->successes), static_cast<std::size_t>(co->trials),
                                   co->level, method);
    });
    emit(psy::toJson(i), co->json);
  });
}

}  // namespace bioaware::cli
