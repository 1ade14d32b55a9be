// `bioaware psychophysics pairwise|ranking --responses FILE.csv [--ci METHOD] [--json]`: the
// analyses of ch. 4.3 on a response file; `psychophysics simulate`: a simulated session.
#include <iostream>
#include <memory>

#include "bioaware/core/error.hpp"
#include "bioaware/psychophysics/adaptive_session.hpp"
#include "bioaware/psychophysics/observer.hpp"
#include "bioaware/psychophysics/pairwise.hpp"
#include "bioaware/psychophysics/ranking.hpp"
#include "bioaware/psychophysics/responses.hpp"
#include "bioaware/psychophysics/session.hpp"
#include "commands.hpp"

namespace bioaware::cli {

namespace psy = bioaware::psychophysics;

void addPsychophysics(CLI::App& app) {
  auto* cmd = app.add_subcommand("psychophysics", "Pairwise and ranking experiments (thesis ch. 4.2-4.3)");
  cmd->require_subcommand(1);
  addPsychophysicsFit(*cmd);

  struct Options {
    std::string responses;
    std::string ci = "wilson";
    bool json = false;
  };
  const char* ci_help = "interval beside (4.7)'s Wald: wald|wald-cc|wilson|wilson-cc|agresti-coull|clopper-pearson|jeffreys";
  auto pw = std::make_shared<Options>();
  auto* pairwise = cmd->add_subcommand(
      "pairwise", "Mean correct per comparison with the Wald (4.7) and Wilson 95% intervals.\n"
                  "Columns: subject,repetition,comparison (SS1..SS5),correct (0|1)");
  pairwise->add_option("--responses", pw->responses, "Response CSV")->required();
  pairwise->add_option("--ci", pw->ci, ci_help)->capture_default_str();
  pairwise->add_flag("--json", pw->json, "Print one JSON object");
  pairwise->callback([pw] {
    const auto method = psy::parseIntervalMethod(pw->ci, "--ci");
    const auto trials = psy::readPairwiseResponses(pw->responses);
    emit(Json{{"comparisons", psy::pairwiseToJson(psy::analyzePairwise(trials), method)},
              {"ci_method", psy::intervalMethodName(method)}},
         pw->json);
  });

  auto rk = std::make_shared<Options>();
  auto* ranking = cmd->add_subcommand(
      "ranking", "Confusion matrix (rows: true specimen, columns: ranked as), relative and total accuracy.\n"
                 "Columns: subject,repetition,specimen,ranked_as (SS1..SS5); 5 rows per ranking");
  ranking->add_option("--responses", rk->responses, "Response CSV")->required();
  ranking->add_option("--ci", rk->ci, ci_help)->capture_default_str();
  ranking->add_flag("--json", rk->json, "Print one JSON object");
  ranking->callback([rk] {
    const auto method = psy::parseIntervalMethod(rk->ci, "--ci");
    Json out = psy::rankingToJson(psy::analyzeRanking(psy::readRankingResponses(rk->responses)), method);
    out["ci_method"] = psy::intervalMethodName(method);
    emit(out, rk->json);
  });

  struct SimOptions {
    std::string protocol = "pairwise";
    std::string out;
    int subjects = 10;
    int repetitions = 3;
    std::uint64_t seed = 1;
    double weber_fraction = 0.1;
    long stop_after = -1;
    bool json = false;
  };
  auto so = std::make_shared<SimOptions>();
  auto* simulate = cmd->add_subcommand(
      "simulate", "Run (or resume) a session answered by the simulated Weber observer; every trial\n"
                  "is appended to --out as it is answered, so an interrupted run resumes where it stopped");
  simulate->add_option("--protocol", so->protocol,
                       "pairwise | ranking | staircase-1u2d | staircase-1u3d | quest (adaptive: subject S01 alone,\n"
                       "stiffer comparisons than SS3, the stiffness difference chosen by the procedure)")
      ->capture_default_str();
  simulate->add_option("--out", so->out, "Session CSV (created, or resumed when it exists)")->required();
  simulate->add_option("--subjects", so->subjects, "Number of subjects")->capture_default_str();
  simulate->add_option("--repetitions", so->repetitions, "Repetitions per subject")->capture_default_str();
  simulate->add_option("--seed", so->seed, "Seed of the schedule and the answers")->capture_default_str();
  simulate->add_option("--weber-fraction", so->weber_fraction, "Observer's Weber fraction w")->capture_default_str();
  simulate->add_option("--stop-after", so->stop_after, "Interrupt after this many new trials (testing)");
  simulate->add_flag("--json", so->json, "Print one JSON object");
  simulate->callback([so] {
    const bool adaptive = so->protocol != "pairwise" && so->protocol != "ranking";
    std::shared_ptr<psy::AdaptiveProcedure> procedure;
    if (adaptive) procedure = psy::makeProcedure(so->protocol, "--protocol");
    if (so->subjects < 1 || so->subjects > 999) throw InputError("--subjects", "must be in 1..999, got " + showValue(so->subjects));
    if (so->repetitions < 1) throw InputError("--repetitions", "must be >= 1, got " + showValue(so->repetitions));
    if (!(so->weber_fraction > 0)) throw InputError("--weber-fraction", "must be > 0, got " + showValue(so->weber_fraction));
    std::vector<std::string> subjects;
    for (int s = 1; s <= so->subjects; ++s) subjects.push_back((s < 10 ? "S0" : "S") + std::to_string(s));
    psy::WeberObserver observer;
    observer.weber_fraction = so->weber_fraction;
    psy::SessionPlan plan;
    psy::TrialResponder respond;
    const double standard = observer.stiffness_N_per_m[psy::kStandard];
    if (adaptive) {
      plan = psy::adaptivePlan(procedure, subjects.front(), standard, so->seed);
      respond = psy::adaptiveObserverResponder(procedure, observer, standard, so->seed);
    } else if (so->protocol == "pairwise") {
      const auto schedule = psy::pairwiseSchedule(subjects, so->repetitions, so->seed);
      plan = psy::pairwisePlan(schedule);
      respond = psy::pairwiseObserverResponder(schedule, observer, so->seed);
    } else {
      const auto schedule = psy::rankingSchedule(subjects, so->repetitions, so->seed);
      plan = psy::rankingPlan(schedule);
      respond = psy::rankingObserverResponder(schedule, observer, so->seed);
    }
    auto answered = std::make_shared<long>(0);
    const long stop_after = so->stop_after;
    const auto status = psy::runSession(plan, so->out, [respond, answered, stop_after](std::size_t i)
                                            -> std::optional<std::vector<std::vector<std::string>>> {
      if (stop_after >= 0 && *answered >= stop_after) return std::nullopt;
      ++*answered;
      return respond(i);
    });
    Json out{{"protocol", so->protocol},
             {"file", so->out},
             {"planned_trials", adaptive ? Json(nullptr) : Json(plan.keys.size())},
             {"resumed_trials", status.resumed_trials},
             {"new_trials", status.new_trials},
             {"dropped_rows", status.dropped_rows},
             {"complete", status.complete}};
    if (adaptive) out["procedure"] = procedure->summary();
    emit(out, so->json);
  });
}

}  // namespace bioaware::cli
