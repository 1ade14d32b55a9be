// The dashboard's Psychophysics page, server side: one pairwise, ranking (ch. 4.2.3) or
// adaptive (staircase, QUEST) session with a subject, answers recorded through the module's
// session runner into the CSV `bioaware psychophysics` reads, results from that file.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bioaware/core/json.hpp"
#include "bioaware/psychophysics/adaptive.hpp"
#include "bioaware/psychophysics/pairwise.hpp"
#include "bioaware/psychophysics/ranking.hpp"

namespace bioaware::server {

/// A validated psy_start or psy_answer message (shape and ranges; parsePsychophysics).
struct PsyRequest {
  enum class Kind { start, answer } kind = Kind::start;
  bool ranking = false;       ///< start: the mode is ranking
  std::string adaptive;       ///< start: "staircase-1u2d" | "staircase-1u3d" | "quest", or empty
  std::string subject;        ///< start: [A-Za-z0-9_-]{1,32}
  int repetitions = 1;        ///< start: 1..10
  std::uint64_t seed = 0;     ///< start: the schedule's seed
  bool seeded = false;        ///< start: seed given (else the server picks one)
  int trial = 0;              ///< answer: 1-based trial number
  int softer_interval = 0;    ///< answer (pairwise, adaptive): 1 or 2, the interval judged softer
  psychophysics::Ranking order{};  ///< answer (ranking): specimens from softest to stiffest
};

/// Validates the fields of a "psy_start" / "psy_answer" message (the caller checked type, id
/// and token). Throws InputError(field, problem).
PsyRequest parsePsychophysics(const Json& j, const std::string& type);

class PsychophysicsSession {
 public:
  /// Sessions are written to `dir`/psychophysics-<mode>-<subject>-<stamp>.csv.
  explicit PsychophysicsSession(std::string dir) : dir_(std::move(dir)) {}

  /// Starts a new session (any running one ends; its file stays). Returns psyJson().
  Json start(const PsyRequest& r, const std::string& stamp);
  /// Records the answer to the current trial (InputError "trial" when no session is running,
  /// it is complete, or `r.trial` is not the current trial). Returns psyJson().
  Json answer(const PsyRequest& r);
  /// {"type":"psy", mode, subject, csv, trials, answered, complete, trial (the current one or
  ///  null), results (from the CSV, through the module's readers and analyses)}; null mode
  ///  when no session was started.
  Json json() const;

 private:
  std::string dir_;
  bool active_ = false, ranking_ = false;
  std::string subject_, csv_;
  std::uint64_t seed_ = 0;
  int repetitions_ = 0;
  std::vector<psychophysics::PairwiseTrial> pairwise_;
  std::vector<psychophysics::RankingTrial> rankings_;
  std::string adaptive_;  ///< the adaptive procedure's name, empty for pairwise and ranking
  /// The procedure as replayed from the session file by the last write() (adaptive modes).
  std::shared_ptr<psychophysics::AdaptiveProcedure> procedure_;
  /// The current adaptive trial's key cells (trial .. stimulus), empty when it has ended.
  std::vector<std::string> adaptive_key_;
  Json adaptive_results_;  ///< the procedure's summary and the fit of the file, after each write()
  std::size_t answered_ = 0;
  std::optional<std::vector<std::vector<std::string>>> pending_;
  std::size_t total() const;
  void write();
  Json adaptiveResults() const;
};

}  // namespace bioaware::server
