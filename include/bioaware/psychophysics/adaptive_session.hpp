// Adaptive discrimination sessions: a staircase or QUEST (adaptive.hpp) chooses how much
// stiffer than the standard each comparison is; trials recorded by the session runner with resume.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "bioaware/psychophysics/adaptive.hpp"
#include "bioaware/psychophysics/observer.hpp"
#include "bioaware/psychophysics/session.hpp"

namespace bioaware::psychophysics {

/// The CSV of an adaptive session, one row a trial:
///   trial,subject,procedure,standard_first,comparison_stiffness_N_per_m,stimulus,response,n_correct,n_total
/// `stimulus` is the stiffness difference comparison - standard in N/m (the procedure's
/// variable), `response` the one judged softer (standard|comparison), n_correct 1 when it is
/// the standard (the softer), n_total 1: the file is an input of `psychophysics fit`, which
/// pools the rows of one stimulus.
///
/// The plan drives `procedure` (fresh, no trial yet): each trial's key is its next stimulus
/// rounded to 6 significant digits (the value written is the value the procedure then sees,
/// on a live run and on resume alike), presentation order from trialRng(seed, trial).
SessionPlan adaptivePlan(const std::shared_ptr<AdaptiveProcedure>& procedure, const std::string& subject,
                         double standard_N_per_m, std::uint64_t seed);

/// The cells after the key for an answer: {response, n_correct, n_total}.
std::vector<std::string> adaptiveAnswer(bool named_standard_softer);

/// The simulated observer's answers to the plan's trials (drawn from trialRng(seed + 1, trial)).
TrialResponder adaptiveObserverResponder(const std::shared_ptr<AdaptiveProcedure>& procedure,
                                         const WeberObserver& observer, double standard_N_per_m, std::uint64_t seed);

/// The stimulus the procedure proposes, as written to the file (6 significant digits).
double roundedStimulus(double stimulus);

}  // namespace bioaware::psychophysics
