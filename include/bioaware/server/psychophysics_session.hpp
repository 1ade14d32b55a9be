// The dashboard's Psychophysics page, server side: one pairwise or ranking session with a
// subject (ch. 4.2.3), trials in the psychophysics module's random schedule, answers recorded
// through its session runner into the CSV `bioaware psychophysics` reads, results from that file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bioaware/core/json.hpp"
#include "bioaware/psychophysics/pairwise.hpp"
#include "bioaware/psychophysics/ranking.hpp"

namespace bioaware::server {

/// A validated psy_start or psy_answer message (shape and ranges; parsePsychophysics).
struct PsyRequest {
  enum class Kind { Start, Answer } kind = Kind::Start;
  bool ranking = false;       ///< start: the mode
  std::string subject;        ///< start: [A-Za-z0-9_-]{1,32}
  int repetitions = 1;        ///< start: 1..10
  std::uint64_t seed = 0;     ///< start: the schedule's seed
  bool seeded = false;        ///< start: seed given (else the server picks one)
  int trial = 0;              ///< answer: 1-based trial number
  int softer_interval = 0;    ///< answer (pairwise): 1 or 2, the presented specimen judged softer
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
  std::size_t answered_ = 0;
  std::optional<std::vector<std::vector<std::string>>> pending_;
  std::size_t total() const { return ranking_ ? rankings_.size() : pairwise_.size(); }
  void write();
};

}  // namespace bioaware::server
