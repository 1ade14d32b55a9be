// `bioaware psychophysics pairwise|ranking --responses FILE.csv [--ci METHOD] [--json]`: the
// analyses of ch. 4.3 on a response file; `psychophysics simulate`: a simulated session.
#include <memory>

#include "args.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/psychophysics/json.hpp"
#include "bioaware/psychophysics/responses.hpp"
#include "bioaware/psychophysics/simulation.hpp"
#include "commands.hpp"

namespace bioaware::cli {

namespace psy = bioaware::psychophysics;

void addPsychophysics(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "psychophysics",
      "Psychophysics of ch. 4.2-4.3: pairwise and ranking analyses, psychometric fits, binomial\n"
      "intervals, simulated and adaptive (staircase, QUEST) sessions");
  cmd->require_subcommand(1);
  addPsychophysicsFit(*cmd);

  struct Options {
    std::string responses;
    std::string ci = "wilson";
    bool json = false;
  };
  const char* ci_help =
      "95% interval beside (4.7)'s Wald (z = 1.96): wald|wald-cc|wilson|wilson-cc|agresti-coull|\n"
      "clopper-pearson|jeffreys (Wilson's z is the exact 1.959964 wherever it is reported)";
  auto pw = std::make_shared<Options>();
  auto* pairwise = cmd->add_subcommand(
      "pairwise", "Mean correct per comparison specimen (SS1, SS2, SS4, SS5 against the standard SS3) with\n"
                  "(4.7)'s Wald and Wilson's 95% intervals (proportions, no unit)");
  pairwise->add_option("--responses", pw->responses,
                       "Response CSV, one row a trial: subject,repetition (integer >= 1),comparison (SS1..SS5\n"
                       "or 1..5),correct (0|1: the softer one named); other columns ignored")
      ->required();
  pairwise->add_option("--ci", pw->ci, ci_help)->capture_default_str();
  pairwise->add_flag("--json", pw->json, "Print one JSON object");
  pairwise->callback([pw] {
    const auto method = psy::parseIntervalMethod(pw->ci, "--ci");
    emit(psy::toJson(psy::analyzePairwise(psy::readPairwiseResponses(pw->responses), method)), pw->json);
  });

  auto rk = std::make_shared<Options>();
  auto* ranking = cmd->add_subcommand(
      "ranking", "Confusion matrix (5 x 5; rows: true specimen SS1..SS5, columns: ranked as SS1..SS5, SS1\n"
                 "the softest), relative and total accuracy (fractions) with 95% intervals");
  ranking->add_option("--responses", rk->responses,
                      "Response CSV: subject,repetition,specimen,ranked_as (SS1..SS5 or 1..5); the 5 rows of\n"
                      "one (subject, repetition) are one ranking, naming every specimen and every rank once")
      ->required();
  ranking->add_option("--ci", rk->ci, ci_help)->capture_default_str();
  ranking->add_flag("--json", rk->json, "Print one JSON object");
  ranking->callback([rk] {
    const auto method = psy::parseIntervalMethod(rk->ci, "--ci");
    emit(psy::toJson(psy::analyzeRanking(psy::readRankingResponses(rk->responses), method)), rk->json);
  });

  struct SimOptions {
    std::string protocol = "pairwise";
    psy::SimulationRequest request;
    long long stop_after = -1;
    bool json = false;
  };
  auto so = std::make_shared<SimOptions>();
  auto* simulate = cmd->add_subcommand(
      "simulate", "Run (or resume) a session answered by the simulated Weber observer (table 4.1's\n"
                  "stiffnesses); every trial is appended to --out as it is answered, so an interrupted run\n"
                  "resumes where it stopped");
  simulate->add_option("--protocol", so->protocol,
                       "pairwise | ranking | staircase-1u2d | staircase-1u3d | quest (adaptive: subject S01 alone,\n"
                       "a comparison stiffer than SS3 by the stimulus the procedure chooses, in N/m)")
      ->capture_default_str();
  simulate->add_option("--out", so->request.out, "Session CSV (created, or resumed when it exists)")->required();
  simulate->add_option("--subjects", so->request.subjects, "Number of subjects, 1..999 (named S01, S02, ...)")
      ->capture_default_str();
  simulate->add_option("--repetitions", so->request.repetitions,
                       "Repetitions per subject, >= 1 (subjects x repetitions <= 10000)")
      ->capture_default_str();
  simulate->add_option("--seed", so->request.seed, "Seed of the schedule and the answers, 0..2^64-1")
      ->capture_default_str();
  simulate->add_option("--weber-fraction", so->request.weber_fraction,
                       "Observer's Weber fraction w, > 0 (no unit: the SD of the perceived ln stiffness)")
      ->capture_default_str();
  auto* stop_after = simulate->add_option("--stop-after", so->stop_after,
                                          "Interrupt after this many new trials, >= 0 (testing a resume)");
  simulate->add_flag("--json", so->json, "Print one JSON object");
  simulate->callback([so, stop_after] {
    psy::SimulationRequest r = so->request;
    r.protocol = psy::parseProtocol(so->protocol, "--protocol");
    if (stop_after->count() > 0) r.stop_after = so->stop_after;
    const auto result = asOptions({{"--subjects", "subjects"},
                                   {"--repetitions", "repetitions"},
                                   {"--weber-fraction", "weber_fraction"},
                                   {"--stop-after", "stop_after"},
                                   {"--out", "out"}},
                                  [&] { return psy::simulateSession(r); });
    emit(psy::toJson(result), so->json);
  });
}

}  // namespace bioaware::cli
