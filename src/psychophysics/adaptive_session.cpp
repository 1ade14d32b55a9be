// Adaptive sessions: the plan whose keys come from a staircase or QUEST, replayed on resume.
#include "bioaware/psychophysics/adaptive_session.hpp"

#include <string>

#include "bioaware/core/number_text.hpp"

namespace bioaware::psychophysics {
namespace {

// Six digits: the stimuli of a plan as its CSV writes them, so a resumed session replays them.
std::string format(double x) { return significant(x, 6); }

bool standardFirst(std::uint64_t seed, std::size_t trial) {
  auto rng = trialRng(seed, trial);
  return std::bernoulli_distribution(0.5)(rng);
}

}  // namespace

double roundedStimulus(double stimulus) { return std::stod(format(stimulus)); }

SessionPlan adaptivePlan(const std::shared_ptr<AdaptiveProcedure>& procedure, const std::string& subject,
                         double standard_N_per_m, std::uint64_t seed) {
  SessionPlan plan;
  plan.header = {"trial", "subject", "procedure", "standard_first", "comparison_stiffness_N_per_m",
                 "stimulus", "response", "n_correct", "n_total"};
  plan.rows_per_trial = 1;
  plan.next_key = [procedure, subject, standard_N_per_m, seed](std::size_t t)
      -> std::optional<std::vector<std::string>> {
    if (procedure->finished()) return std::nullopt;
    const double x = roundedStimulus(procedure->next());
    return std::vector<std::string>{std::to_string(t + 1), subject, procedure->name(),
                                    standardFirst(seed, t) ? "1" : "0", format(standard_N_per_m + x), format(x)};
  };
  plan.record = [procedure](const std::vector<std::vector<std::string>>& rows) {
    const auto& row = rows.front();  // one row a trial; the file's own cells, checked against the key
    procedure->update(std::stod(row[5]), row[7] == "1");
  };
  return plan;
}

std::vector<std::string> adaptiveAnswer(bool named_standard_softer) {
  return {named_standard_softer ? "standard" : "comparison", named_standard_softer ? "1" : "0", "1"};
}

TrialResponder adaptiveObserverResponder(const std::shared_ptr<AdaptiveProcedure>& procedure,
                                         const WeberObserver& observer, double standard_N_per_m, std::uint64_t seed) {
  return [procedure, observer, standard_N_per_m, seed](std::size_t t)
             -> std::optional<std::vector<std::vector<std::string>>> {
    const double comparison = standard_N_per_m + roundedStimulus(procedure->next());
    auto rng = trialRng(seed + 1, t);
    // The comparison is the stiffer: a correct answer names the standard softer.
    return std::vector<std::vector<std::string>>{
        adaptiveAnswer(simulateDiscrimination(observer, standard_N_per_m, comparison, rng))};
  };
}

}  // namespace bioaware::psychophysics
