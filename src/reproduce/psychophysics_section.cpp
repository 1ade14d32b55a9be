// Reproduction of ch. 4.3: the ranking tables 4.2-4.4 recomputed from per-trial rankings
// reconstructed from them, the pairwise experiment (fig. 4.13) run by Weber observers fitted
// to each condition's ranking accuracy, and psychometric fits of those trials.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bioaware/core/csv.hpp"
#include "bioaware/psychophysics/json.hpp"
#include "bioaware/psychophysics/observer.hpp"
#include "bioaware/psychophysics/pairwise.hpp"
#include "bioaware/psychophysics/ranking.hpp"
#include "bioaware/psychophysics/responses.hpp"
#include "bioaware/psychophysics/session.hpp"
#include "bioaware/psychophysics/thesis_tables.hpp"
#include "bioaware/reproduce/sections.hpp"
#include "psychophysics_fits.hpp"

namespace bioaware::reproduce {
namespace {

namespace psy = bioaware::psychophysics;

std::string conditionName(const std::string& c) {
  if (c == "casr") return "discrete CASR";
  if (c == "fyd") return "FYD";
  if (c == "fyd_vr") return "FYD + VR";
  return c;
}

/// The trials as the response CSV the CLI reads (subject,repetition,specimen,ranked_as).
std::string rankingCsv(const std::vector<psy::RankingTrial>& trials) {
  std::ostringstream s;
  s << "subject,repetition,specimen,ranked_as\n";
  for (const auto& t : trials) {
    for (int i = 0; i < psy::kSpecimenCount; ++i) {
      s << t.subject << ',' << t.repetition << ',' << psy::specimenLabel(i) << ','
        << psy::specimenLabel(t.ranked_as[i]) << '\n';
    }
  }
  return s.str();
}

/// Exact coverage of an interval (at its z) for a binomial(n, p) sample.
double coverage(psy::Interval (*interval)(std::size_t, std::size_t, double), double z, double p, std::size_t n) {
  double c = 0.0;
  for (std::size_t k = 0; k <= n; ++k) {
    const auto ci = interval(k, n, z);
    if (ci.lower <= p && p <= ci.upper) {
      c += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                    (k ? k * std::log(p) : 0.0) + (n - k ? (n - k) * std::log1p(-p) : 0.0));
    }
  }
  return c;
}

Json runPsychophysics(Context& ctx) {
  const auto tables = psy::loadThesisRankingTables(psy::defaultThesisRankingTablesPath());
  const bool write = std::filesystem::is_directory(ctx.outDir());
  Json ranking = Json::object(), pairwise = Json::object();

  Plot fig413{"fig4_13.png", "Pairwise discrimination against SS3 (cf. fig. 4.13)", "comparison specimen SSk",
              "fraction correct", false, {}, ""};
  Plot weber{"psychophysics_weber_fit.png", "Ranking accuracy of the Weber observer", "Weber fraction w",
             "expected total ranking accuracy", false, {}, ""};
  {
    Plot::Series curve{"model (quadrature)", {}, {}, "-"};
    psy::WeberObserver o;
    for (int k = 0; k <= 40; ++k) {
      o.weber_fraction = 0.02 * std::pow(10.0, k / 40.0 * 1.3);  // 0.02 .. 0.4
      curve.x.push_back(o.weber_fraction);
      curve.y.push_back(psy::expectedRankingAccuracy(o));
    }
    weber.series.push_back(curve);
  }

  const int subjects = 10, repetitions = 3;  // ch. 4.2.1: 10 subjects per experiment, 3 repetitions
  ctx.addRegime({"reconstructed", "the 30 rankings of each condition rebuilt from tables 4.2-4.4 (circular: the "
                 "tables are the input)", {{"rankings_per_condition", 30}, {"source", "models/psychophysics tables 4.2-4.4"}}});
  ctx.addRegime({"fitted_observer", "simulated pairwise sessions of Weber observers fitted to each table's accuracy",
                 {{"subjects", subjects}, {"repetitions", repetitions}, {"standard", "SS3"}}});
  const char* colours[] = {"r", "b", "g"};
  std::vector<PairwiseCondition> conditions;
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const auto& table = tables[k];
    const std::string colour = colours[k % 3];
    const double offset = 0.2 * (static_cast<double>(k) - 1.0);  // side by side around SSk
    // Ranking: trials reconstructed from the table, written as a response file, read back
    // by the CLI's reader and analysed; nothing of the table's percentages is used.
    const auto trials = psy::reconstructRankingTrials(table);
    const std::string csv = rankingCsv(trials);
    if (write) std::ofstream(ctx.outDir() + "/psychophysics_" + table.condition + "_ranking.csv") << csv;
    const auto reread = psy::rankingResponses(CsvTable::parse(csv, table.id + " reconstructed trials"));
    const auto result = psy::analyzeRanking(reread);
    const double w = psy::fitWeberFraction(psy::kTable41Stiffness_N_per_m, result.total_accuracy);
    Json r = psy::toJson(result);
    r["table"] = table.id;
    r["weber_fraction"] = w;
    {  // what the fitted observer would give: compare its pattern with the table's
      psy::WeberObserver fitted;
      fitted.weber_fraction = w;
      r["model_confusion_fraction"] = matrixToJson(psy::expectedRankingConfusion(fitted));
    }
    r["total_accuracy_as_printed_percent"] = psy::percentAsPrinted(result.total_accuracy);
    ranking[table.condition] = r;

    ctx.addFigure({table.id + ".total", conditionName(table.condition) +
                       " ranking total accuracy, recomputed from 30 reconstructed rankings (whole %, truncated as printed)",
                   table.stated_total_percent / 100.0, psy::percentAsPrinted(result.total_accuracy) / 100.0,
                   "fraction", "higher", "consistency", "reconstructed", 2.5, 0.005});
    for (int i = 0; i < psy::kSpecimenCount; ++i) {
      ctx.addFigure({table.id + "." + psy::specimenLabel(i), conditionName(table.condition) + " relative accuracy of " +
                         psy::specimenLabel(i) + " (whole %, truncated as printed)",
                     table.stated_relative_percent[i] / 100.0,
                     psy::percentAsPrinted(result.relative_accuracy[i]) / 100.0, "fraction", "higher", "consistency",
                     "reconstructed", 2.5, 0.005});
    }
    weber.series.push_back({conditionName(table.condition) + " (fit)", {w}, {result.total_accuracy}, colour + "o"});

    // Pairwise: the thesis gives fig. 4.13 as a plot only; its observers are modelled by
    // the Weber fraction fitted to the same condition's ranking accuracy.
    psy::WeberObserver observer;
    observer.weber_fraction = w;
    std::vector<std::string> names;
    for (int s = 1; s <= subjects; ++s) names.push_back((s < 10 ? "S0" : "S") + std::to_string(s));
    const std::uint64_t seed = 4130 + k;
    const auto schedule = psy::pairwiseSchedule(names, repetitions, seed);
    const auto respond = psy::pairwiseObserverResponder(schedule, observer, seed);
    std::vector<psy::PairwiseTrial> answered;
    if (write) {  // the real session runner, its file read back by the CLI's reader
      const std::string path = ctx.outDir() + "/psychophysics_" + table.condition + "_pairwise.csv";
      std::filesystem::remove(path);
      psy::runSession(psy::pairwisePlan(schedule), path, respond);
      answered = psy::readPairwiseResponses(path);
    } else {  // the same answers without a file
      answered = schedule;
      for (std::size_t i = 0; i < schedule.size(); ++i) answered[i].correct = (*respond(i))[0][1] == "1";
    }
    const auto analysis = psy::analyzePairwise(answered);
    conditions.push_back({table.condition, conditionName(table.condition), colour, w, answered});
    Json model = Json::object(), cover = Json::object();
    Plot::Series mean{conditionName(table.condition) + " simulated", {}, {}, colour + "o"};
    Plot::Series bars{conditionName(table.condition) + " Wilson 95%", {}, {}, colour + "-"};
    Plot::Series predicted{conditionName(table.condition) + " model", {}, {}, colour + "x"};
    for (const auto& c : analysis.comparisons) {
      const double p = psy::pairwiseCorrectProbability(observer, c.comparison, psy::kStandard);
      const std::string label = psy::specimenLabel(c.comparison);
      model[label] = p;
      cover[label] = {{"wald", coverage(psy::waldInterval, psy::kThesisZ95, p, c.n)},
                      {"wilson", coverage(psy::wilsonInterval, psy::kZ95, p, c.n)}};
      const double x = c.comparison + 1 + offset;
      mean.x.push_back(x);
      mean.y.push_back(c.mean_correct);
      predicted.x.push_back(x);
      predicted.y.push_back(p);
      bars.x.insert(bars.x.end(), {x, x, NAN});
      bars.y.insert(bars.y.end(), {c.wilson_95.lower, c.wilson_95.upper, NAN});
    }
    fig413.series.push_back(mean);
    fig413.series.push_back(bars);
    fig413.series.push_back(predicted);
    pairwise[table.condition] = {{"weber_fraction", w},
                                 {"subjects", subjects},
                                 {"repetitions", repetitions},
                                 {"model_correct", model},
                                 {"interval_coverage", cover},
                                 {"comparisons", psy::toJson(analysis)["comparisons"]}};
    ctx.addFigure({"fig4.13." + table.condition + ".SS4",
                   conditionName(table.condition) + " SS4-SS3 P(correct) of the observer fitted to " + table.id +
                       " (thesis: plot only)",
                   std::nullopt, model["SS4"].get<double>(), "fraction", "higher", "prediction", "fitted_observer"});
  }
  fig413.caption =
      "Simulated pairwise sessions (10 subjects x 3 repetitions) of Weber observers fitted to the ranking "
      "accuracy of tables 4.2-4.4; bars: Wilson 95% intervals; x: the model's P(correct).";
  weber.caption = "Expected total ranking accuracy against the Weber fraction; dots: the fits to tables 4.2-4.4.";
  for (const auto& table : tables) fig413.figures.push_back("fig4.13." + table.condition + ".SS4");
  ctx.addPlot(fig413);
  ctx.addPlot(weber);
  const Json fits = fitPairwiseConditions(ctx, conditions);
  const Json coverage = psychometricCoverage(ctx);
  return Json{{"psychophysics",
               {{"ranking", ranking}, {"pairwise", pairwise}, {"psychometric_fits", fits}, {"psychometric_coverage", coverage}}}};
}

}  // namespace

Section psychophysicsSection() {
  return {"psychophysics", "ranking tables 4.2-4.4 recomputed from trials; pairwise (fig. 4.13) by fitted observers",
          runPsychophysics, "softness"};
}

}  // namespace bioaware::reproduce
