// The psychophysics results as JSON, one function per result struct, keys equal to fields.
#include "bioaware/psychophysics/json.hpp"

namespace bioaware::psychophysics {
namespace {

Json optionalPair(const std::optional<Interval>& interval) {
  return interval ? intervalPair(*interval) : Json(nullptr);
}

Json parameterIntervals(const ParameterIntervals& p) {
  return Json{{"threshold", intervalPair(p.threshold)}, {"width", intervalPair(p.width)}, {"lapse", intervalPair(p.lapse)}};
}

}  // namespace

Json toJson(const Interval& interval) {
  return Json{{"lower", numberOrNull(interval.lower)}, {"upper", numberOrNull(interval.upper)}};
}

Json intervalPair(const Interval& interval) {
  return Json::array({numberOrNull(interval.lower), numberOrNull(interval.upper)});
}

Json toJson(const ProportionEstimate& e) {
  return Json{{"n", e.n},
              {"correct", e.correct},
              {"mean_correct", numberOrNull(e.mean_correct)},
              {"wald_95", intervalPair(e.wald_95)},
              {"wilson_95", intervalPair(e.wilson_95)}};
}

Json toJson(const ComparisonResult& c) {
  Json j = toJson(static_cast<const ProportionEstimate&>(c));
  j["ci95"] = intervalPair(c.ci95);
  return j;
}

Json toJson(const PairwiseAnalysis& a) {
  Json comparisons = Json::object();
  for (const auto& c : a.comparisons) comparisons[specimenLabel(c.comparison)] = toJson(c);
  return Json{{"comparisons", comparisons}, {"ci_method", toString(a.ci_method)}};
}

Json toJson(const RankingResult& r) {
  Json confusion = Json::array(), relative = Json::array(), relative_wald = Json::array(), relative_ci = Json::array();
  for (int i = 0; i < kSpecimenCount; ++i) {
    Json row = Json::array();
    for (int j = 0; j < kSpecimenCount; ++j) row.push_back(r.confusion(i, j));
    confusion.push_back(row);
    relative.push_back(numberOrNull(r.relative_accuracy[i]));
    relative_wald.push_back(optionalPair(r.relative_accuracy_wald_95[i]));
    relative_ci.push_back(optionalPair(r.relative_accuracy_ci95[i]));
  }
  return Json{{"confusion", confusion},
              {"relative_accuracy", relative},
              {"total_accuracy", numberOrNull(r.total_accuracy)},
              {"rankings", r.rankings},
              {"relative_accuracy_wald_95", relative_wald},
              {"total_accuracy_wald_95", optionalPair(r.total_accuracy_wald_95)},
              {"relative_accuracy_ci95", relative_ci},
              {"total_accuracy_ci95", optionalPair(r.total_accuracy_ci95)},
              {"ci_method", toString(r.ci_method)}};
}

Json toJson(const PsychometricFit& fit) {
  Json levels = Json::array();
  for (const auto& l : fit.levels) {
    levels.push_back(
        {{"stimulus", l.stimulus}, {"n_correct", l.n_correct}, {"n_total", l.n_total}, {"psi", numberOrNull(l.psi)}});
  }
  Json j{{"threshold", numberOrNull(fit.threshold)},
         {"width", numberOrNull(fit.width)},
         {"lapse", numberOrNull(fit.lapse)},
         {"guess", numberOrNull(fit.guess)},
         {"deviance", numberOrNull(fit.deviance)},
         {"ci95", parameterIntervals(fit.ci95)},
         {"gof_p", numberOrNull(fit.gof_p)},
         {"jnd", numberOrNull(fit.jnd)},
         {"levels", levels},
         {"parameter_unit", toString(fit.parameter_unit)},
         {"threshold_stimulus", numberOrNull(fit.threshold_stimulus)},
         {"threshold_stimulus_ci95", intervalPair(fit.threshold_stimulus_ci95)},
         {"jnd_stimulus", numberOrNull(fit.jnd_stimulus)},
         {"jnd_stimulus_ci95", intervalPair(fit.jnd_stimulus_ci95)}};
  if (fit.weber_fraction) j["weber_fraction"] = numberOrNull(*fit.weber_fraction);
  return j;
}

Json toJson(const ProcedureSummary& s) {
  Json j{{"procedure", s.procedure}, {"trials", s.trials}};
  if (s.reversals) j["reversals"] = *s.reversals;
  j["threshold"] = numberOrNull(s.threshold);
  if (s.log10_threshold_mean) j["log10_threshold_mean"] = numberOrNull(*s.log10_threshold_mean);
  if (s.log10_threshold_sd) j["log10_threshold_sd"] = numberOrNull(*s.log10_threshold_sd);
  if (s.threshold_ci95) j["threshold_ci95"] = intervalPair(*s.threshold_ci95);
  j["target_p"] = s.target_p;
  j["finished"] = s.finished;
  return j;
}

Json toJson(const SimulationResult& r) {
  Json j{{"protocol", toString(r.protocol)},
         {"file", r.file},
         {"planned_trials", r.planned_trials ? Json(*r.planned_trials) : Json(nullptr)},
         {"resumed_trials", r.resumed_trials},
         {"new_trials", r.new_trials},
         {"dropped_rows", r.dropped_rows},
         {"complete", r.complete}};
  if (r.procedure) j["procedure"] = toJson(*r.procedure);
  return j;
}

}  // namespace bioaware::psychophysics
