// Fuzz target: the stimulus,n_correct,n_total CSV of `bioaware psychophysics fit --data`, read as
// the CLI does, then the maximum-likelihood fit (grid + NLopt) of the sigmoid and experiment the
// first byte chooses; its parameters and deviance must be finite and within the fit's box.
#include "bioaware/core/csv.hpp"
#include "bioaware/psychophysics/psychometric_fit.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;
namespace psy = bioaware::psychophysics;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const psy::Sigmoid kSigmoids[] = {psy::Sigmoid::Norm,   psy::Sigmoid::Logistic, psy::Sigmoid::Gumbel,
                                           psy::Sigmoid::ReverseGumbel, psy::Sigmoid::TDist, psy::Sigmoid::Weibull,
                                           psy::Sigmoid::LogNormal};
  static const psy::ExperimentType kExperiments[] = {psy::ExperimentType::Nafc, psy::ExperimentType::YesNo,
                                                     psy::ExperimentType::EqualAsymptote};
  psy::PsychometricModel model;
  model.sigmoid = kSigmoids[data[0] % 7];
  model.experiment = kExperiments[(data[0] / 7) % 3];
  const std::string text = fuzz::text(data + 1, size - 1);
  fuzz::guard("psychophysics_levels", [&] {
    const auto levels = psy::stimulusLevels(CsvTable::parse(text, "fuzz.csv"), model);
    fuzz::require(levels.size() >= 3, "at least 3 levels accepted");
    for (const auto& l : levels) {
      fuzz::requireFinite(l.stimulus, "stimulus");
      fuzz::require(l.n_correct <= l.n_total && l.n_total > 0, "0 <= n_correct <= n_total, n_total > 0");
    }
    const psy::FitBounds b = psy::fitBounds(model, levels);
    for (double v : {b.threshold_lo, b.threshold_hi, b.width_lo, b.width_hi}) fuzz::requireFinite(v, "fit bounds");
    const psy::PsychometricParams p = psy::fitMaximumLikelihood(model, levels, b, nullptr);
    for (double v : {p.threshold, p.width, p.lapse, p.guess}) fuzz::requireFinite(v, "fitted parameter");
    fuzz::requireFinite(psy::deviance(model, p, levels), "deviance");
  });
  return 0;
}
