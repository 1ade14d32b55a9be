// The session runner: plays a planned list of trials, appends every trial to a CSV flushed
// (and fsync'ed) as soon as it is answered, and resumes an interrupted session from its file.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <optional>
#include <string>
#include <vector>

#include "bioaware/psychophysics/observer.hpp"
#include "bioaware/psychophysics/pairwise.hpp"
#include "bioaware/psychophysics/ranking.hpp"

namespace bioaware::psychophysics {

/// A session's plan: the CSV header, and for every trial the leading "key" cells that every
/// row of that trial starts with (they identify the trial on resume). A trial writes
/// `rows_per_trial` rows (1 for pairwise, 5 for a ranking).
struct SessionPlan {
  std::vector<std::string> header;
  std::size_t rows_per_trial = 1;
  std::vector<std::vector<std::string>> keys;  ///< one per trial, size() <= header.size()
  /// Adaptive sessions (adaptive.hpp): the key of trial t, known only once trials < t are
  /// answered, or nullopt when the procedure has ended. Used instead of `keys` when set.
  std::function<std::optional<std::vector<std::string>>(std::size_t trial)> next_key;
  /// Called with the rows of every complete trial, in order: those found in the file on
  /// resume, then each one answered, so an adaptive procedure replays its history.
  std::function<void(const std::vector<std::vector<std::string>>& rows)> record;
};

/// Answers trial `index`: the cells after the key of each of its rows, or nullopt when the
/// session is interrupted (the subject stops, the device fails); nothing is written then.
using TrialResponder =
    std::function<std::optional<std::vector<std::vector<std::string>>>(std::size_t index)>;

struct SessionStatus {
  std::size_t resumed_trials = 0;  ///< complete trials found in the file at start
  std::size_t new_trials = 0;      ///< trials answered and written by this run
  std::size_t dropped_rows = 0;    ///< rows of an incomplete last trial (or a torn line) removed
  bool complete = false;           ///< every planned trial is in the file
};

/// Runs (or resumes) the session in `csv_path`. An existing file must hold the same header
/// and, row by row, the plan's keys (else InputError naming the line: a different session);
/// a torn last line or an incomplete last trial is cut away and that trial asked again.
SessionStatus runSession(const SessionPlan& plan, const std::string& csv_path,
                         const TrialResponder& respond);

/// Pairwise plan: header trial,subject,repetition,comparison,standard_first,response,correct;
/// the responder gives {response ("standard"|"comparison": the one judged softer), correct}.
SessionPlan pairwisePlan(const std::vector<PairwiseTrial>& schedule);
/// Ranking plan: header trial,subject,repetition,presentation,specimen,ranked_as (5 rows a
/// trial; presentation is the order shown, e.g. "SS3-SS1-SS5-SS2-SS4"); the responder gives
/// per specimen i (in order SS1..SS5) {specimen, ranked_as}.
SessionPlan rankingPlan(const std::vector<RankingTrial>& schedule);

/// The generator of trial `index` of a session seeded `seed` (schedules and simulated answers).
std::mt19937_64 trialRng(std::uint64_t seed, std::size_t index);

/// Responders from the simulated observer: trial i's answer is drawn from an RNG seeded by
/// (seed, i), so a resumed session writes exactly what an uninterrupted one would.
TrialResponder pairwiseObserverResponder(const std::vector<PairwiseTrial>& schedule,
                                         const WeberObserver& observer, std::uint64_t seed,
                                         int standard = kStandard);
TrialResponder rankingObserverResponder(const std::vector<RankingTrial>& schedule,
                                        const WeberObserver& observer, std::uint64_t seed);

}  // namespace bioaware::psychophysics
