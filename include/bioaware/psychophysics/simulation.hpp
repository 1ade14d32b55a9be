// A whole simulated session (`psychophysics simulate`): a pairwise, ranking or adaptive session
// answered by the Weber observer, recorded (or resumed) by the session runner into one CSV.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "bioaware/psychophysics/adaptive.hpp"

namespace bioaware::psychophysics {

/// The protocols a session runs: the thesis's two (ch. 4.2.3) and the adaptive procedures.
enum class Protocol { Pairwise, Ranking, Staircase1u2d, Staircase1u3d, Quest };
/// "pairwise" | "ranking" | "staircase-1u2d" | "staircase-1u3d" | "quest"; InputError(field, ..) else.
Protocol parseProtocol(const std::string& text, const std::string& field);
/// The protocol's word, as `--protocol` takes it and the result's `protocol` prints it.
std::string toString(Protocol protocol);

/// The most subjects of one simulated session (named S01 .. S999).
inline constexpr int kMaxSubjects = 999;

struct SimulationRequest {
  Protocol protocol = Protocol::Pairwise;
  std::string out;              ///< the session CSV: created, or resumed when it exists
  int subjects = 10;            ///< 1..kMaxSubjects, named S01, S02, ...; adaptive sessions: S01 alone
  int repetitions = 3;          ///< >= 1 per subject; subjects x repetitions <= kMaxSessionsPerSchedule
  std::uint64_t seed = 1;       ///< of the schedule and of the answers
  double weber_fraction = 0.1;  ///< the observer's w (> 0, finite; no unit: SD of the perceived ln k)
  /// Stop after this many new trials (>= 0), as an interrupted session does; none: to the end.
  std::optional<long long> stop_after;
};

/// The fields are the JSON keys of `psychophysics simulate --json`.
struct SimulationResult {
  Protocol protocol = Protocol::Pairwise;
  std::string file;
  std::optional<std::size_t> planned_trials;  ///< the schedule's trials; none for adaptive ones (open-ended)
  std::size_t resumed_trials = 0;             ///< complete trials found in the file at start
  std::size_t new_trials = 0;                 ///< trials answered and written by this run
  std::size_t dropped_rows = 0;               ///< rows of an incomplete last trial (or a torn line) removed
  bool complete = false;                      ///< every planned trial is in the file
  std::optional<ProcedureSummary> procedure;  ///< adaptive protocols: the procedure's state at the end
};

/// Runs (or resumes) the session: the observer (table 4.1's stiffnesses, w) answers every
/// trial; the standard is SS3, adaptive sessions compare it with a stiffer 118 + x N/m, x from
/// the procedure. InputError naming the request's field (`subjects`, `repetitions`,
/// `weber_fraction`, `stop_after`, `out`) or the file's line.
SimulationResult simulateSession(const SimulationRequest& request);

}  // namespace bioaware::psychophysics
