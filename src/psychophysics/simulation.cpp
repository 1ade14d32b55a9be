// `psychophysics simulate`: the request checked, the plan and the observer's responder built,
// the session run (or resumed) through runSession.
#include "bioaware/psychophysics/simulation.hpp"

#include <cmath>
#include <memory>

#include "bioaware/core/error.hpp"
#include "bioaware/psychophysics/adaptive_session.hpp"
#include "bioaware/psychophysics/session.hpp"

namespace bioaware::psychophysics {
namespace {

struct ProtocolWord {
  Protocol protocol;
  const char* word;
};
constexpr ProtocolWord kProtocolWords[] = {
    {Protocol::Pairwise, "pairwise"},           {Protocol::Ranking, "ranking"},
    {Protocol::Staircase1u2d, "staircase-1u2d"}, {Protocol::Staircase1u3d, "staircase-1u3d"},
    {Protocol::Quest, "quest"},
};

bool isAdaptive(Protocol p) { return p != Protocol::Pairwise && p != Protocol::Ranking; }

/// "S01", ..., "S99", "S100", ...
std::vector<std::string> subjectNames(int count) {
  std::vector<std::string> names;
  for (int s = 1; s <= count; ++s) names.push_back((s < 10 ? "S0" : "S") + std::to_string(s));
  return names;
}

}  // namespace

Protocol parseProtocol(const std::string& text, const std::string& field) {
  for (const auto& p : kProtocolWords)
    if (text == p.word) return p.protocol;
  throw InputError(field, "expected pairwise|ranking|staircase-1u2d|staircase-1u3d|quest, got " + showValue(text));
}

std::string toString(Protocol protocol) {
  for (const auto& p : kProtocolWords)
    if (p.protocol == protocol) return p.word;
  return "?";
}

SimulationResult simulateSession(const SimulationRequest& r) {
  if (r.subjects < 1 || r.subjects > kMaxSubjects) {
    throw InputError("subjects", "must be in 1.." + std::to_string(kMaxSubjects) + ", got " + std::to_string(r.subjects));
  }
  if (r.repetitions < 1) throw InputError("repetitions", "must be >= 1, got " + std::to_string(r.repetitions));
  if (!(r.weber_fraction > 0 && std::isfinite(r.weber_fraction))) {
    throw InputError("weber_fraction", "must be finite and > 0, got " + showValue(r.weber_fraction));
  }
  if (r.stop_after && *r.stop_after < 0) throw InputError("stop_after", "must be >= 0, got " + std::to_string(*r.stop_after));
  if (r.out.empty()) throw InputError("out", "needs the path of the session CSV");
  const auto subjects = subjectNames(r.subjects);
  WeberObserver observer;
  observer.weber_fraction = r.weber_fraction;
  const double standard = observer.stiffness_N_per_m[kStandard];
  SessionPlan plan;
  TrialResponder respond;
  std::shared_ptr<AdaptiveProcedure> procedure;
  if (isAdaptive(r.protocol)) {
    procedure = makeProcedure(toString(r.protocol), "protocol");
    plan = adaptivePlan(procedure, subjects.front(), standard, r.seed);
    respond = adaptiveObserverResponder(procedure, observer, standard, r.seed);
  } else if (r.protocol == Protocol::Pairwise) {
    const auto schedule = pairwiseSchedule(subjects, r.repetitions, r.seed);
    plan = pairwisePlan(schedule);
    respond = pairwiseObserverResponder(schedule, observer, r.seed);
  } else {
    const auto schedule = rankingSchedule(subjects, r.repetitions, r.seed);
    plan = rankingPlan(schedule);
    respond = rankingObserverResponder(schedule, observer, r.seed);
  }
  long long answered = 0;
  const auto status = runSession(plan, r.out, [&](std::size_t i) -> std::optional<std::vector<std::vector<std::string>>> {
    if (r.stop_after && answered >= *r.stop_after) return std::nullopt;
    ++answered;
    return respond(i);
  });
  SimulationResult out;
  out.protocol = r.protocol;
  out.file = r.out;
  if (!procedure) out.planned_trials = plan.keys.size();
  out.resumed_trials = status.resumed_trials;
  out.new_trials = status.new_trials;
  out.dropped_rows = status.dropped_rows;
  out.complete = status.complete;
  if (procedure) out.procedure = procedure->summary();
  return out;
}

}  // namespace bioaware::psychophysics
