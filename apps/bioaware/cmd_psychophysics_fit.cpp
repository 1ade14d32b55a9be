// `bioaware psychophysics fit`: a psychometric function fitted to stimulus,n_correct,n_total;
// `bioaware psychophysics ci`: one binomial interval by any of the common methods.
#include <cmath>
#include <memory>

#include "bioaware/core/error.hpp"
#include "bioaware/psychophysics/intervals.hpp"
#include "bioaware/psychophysics/psychometric_fit.hpp"
#include "commands.hpp"

namespace bioaware::cli {

namespace psy = bioaware::psychophysics;

void addPsychophysicsFit(CLI::App& cmd) {
  struct FitOptions {
    std::string data, sigmoid = "weibull", experiment = "2afc", intervals = "profile";
    double threshold_pc = 0.5, jnd_pc = 0.75, reference = NAN;
    int bootstrap = 999;
    std::uint64_t seed = 1;
    bool json = false;
  };
  auto fo = std::make_shared<FitOptions>();
  auto* fit = cmd.add_subcommand(
      "fit", "Psychometric function fit (psignifit 4's parameterisation): ML by grid + NLopt, deviance,\n"
             "95% intervals of threshold, width and lapse by profile likelihood (or bootstrap percentiles),\n"
             "the parametric bootstrap's goodness-of-fit p, the JND.\n"
             "Columns: stimulus,n_correct,n_total (rows of one stimulus are pooled)");
  fit->add_option("--data", fo->data, "CSV with columns stimulus,n_correct,n_total")->required();
  fit->add_option("--sigmoid", fo->sigmoid, "weibull|logistic|norm|gumbel|rgumbel|logn|tdist")->capture_default_str();
  fit->add_option("--experiment", fo->experiment, "2afc|nafc:N|yesno|equal-asymptote")->capture_default_str();
  fit->add_option("--threshold-pc", fo->threshold_pc, "F(threshold) = this (psignifit's threshPC)")->capture_default_str();
  fit->add_option("--jnd-pc", fo->jnd_pc, "performance level of the JND: Psi(jnd) = this")->capture_default_str();
  fit->add_option("--bootstrap", fo->bootstrap, "parametric bootstrap samples (0: none)")->capture_default_str();
  fit->add_option("--intervals", fo->intervals, "ci95 by profile (likelihood) | bootstrap (percentiles)")
      ->capture_default_str();
  fit->add_option("--seed", fo->seed, "seed of the bootstrap")->capture_default_str();
  fit->add_option("--reference", fo->reference, "reference stimulus: adds weber_fraction = jnd / reference");
  fit->add_flag("--json", fo->json, "Print one JSON object");
  fit->callback([fo] {
    psy::PsychometricModel model;
    model.sigmoid = psy::parseSigmoid(fo->sigmoid, "--sigmoid");
    psy::parseExperiment(fo->experiment, "--experiment", model);
    if (!(fo->threshold_pc > 0 && fo->threshold_pc < 1))
      throw InputError("--threshold-pc", "must lie in (0, 1), got " + showValue(fo->threshold_pc));
    if (!(fo->jnd_pc > 0 && fo->jnd_pc < 1)) throw InputError("--jnd-pc", "must lie in (0, 1), got " + showValue(fo->jnd_pc));
    if (fo->bootstrap < 0 || fo->bootstrap > 100000)
      throw InputError("--bootstrap", "must be in 0..100000, got " + showValue(fo->bootstrap));
    if (!std::isnan(fo->reference) && !(fo->reference > 0 && std::isfinite(fo->reference)))
      throw InputError("--reference", "must be a finite stimulus > 0, got " + showValue(fo->reference));
    if (fo->intervals != "profile" && fo->intervals != "bootstrap")
      throw InputError("--intervals", "expected profile or bootstrap, got " + showValue(fo->intervals));
    model.threshold_pc = fo->threshold_pc;
    const auto levels = psy::readStimulusLevels(fo->data, model);
    psy::FitOptions options;
    options.bootstrap_samples = fo->bootstrap;
    options.seed = fo->seed;
    options.jnd_pc = fo->jnd_pc;
    options.intervals = fo->intervals == "profile" ? psy::IntervalKind::profile : psy::IntervalKind::bootstrap;
    const auto result = psy::fitPsychometric(model, levels, options);
    Json out = psy::fitToJson(result);
    if (!std::isnan(fo->reference)) out["weber_fraction"] = numberOrNull(result.jnd / fo->reference);
    emit(out, fo->json);
  });

  struct CiOptions {
    long long successes = -1, trials = -1;
    double level = 0.95;
    std::string method = "wilson";
    bool json = false;
  };
  auto co = std::make_shared<CiOptions>();
  auto* ci = cmd.add_subcommand("ci", "Confidence interval of a binomial proportion K/N, R's conventions (cards, prop.test, binom.test)");
  ci->add_option("--successes", co->successes, "K")->required();
  ci->add_option("--trials", co->trials, "N")->required();
  ci->add_option("--level", co->level, "confidence level in (0, 1)")->capture_default_str();
  ci->add_option("--method", co->method, "wald|wald-cc|wilson|wilson-cc|agresti-coull|clopper-pearson|jeffreys")
      ->capture_default_str();
  ci->add_flag("--json", co->json, "Print one JSON object");
  ci->callback([co] {
    const auto method = psy::parseIntervalMethod(co->method, "--method");
    if (co->trials < 1) throw InputError("--trials", "must be >= 1, got " + showValue(co->trials));
    if (co->successes < 0) throw InputError("--successes", "must be >= 0, got " + showValue(co->successes));
    if (co->successes > co->trials)
      throw InputError("--successes", "must not exceed --trials " + std::to_string(co->trials) + ", got " +
                                          showValue(co->successes));
    if (!(co->level > 0 && co->level < 1)) throw InputError("--level", "must lie in (0, 1), got " + showValue(co->level));
    const auto i = psy::binomialInterval(static_cast<std::size_t>(co->successes), static_cast<std::size_t>(co->trials),
                                         co->level, method);
    emit(Json{{"lower", i.lo}, {"upper", i.hi}}, co->json);
  });
}

}  // namespace bioaware::cli
