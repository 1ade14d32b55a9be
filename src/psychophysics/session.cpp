// The session runner with resume, and the pairwise and ranking plans and observer responders.
#include "bioaware/psychophysics/session.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "bioaware/core/error.hpp"

namespace bioaware::psychophysics {
namespace {

std::string joinCells(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) s += ',';
    s += cells[i];
  }
  return s;
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line) {
    if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell.push_back(c);
    }
  }
  cells.push_back(cell);
  return cells;
}

/// A cell of column `column` (a subject's name, an answer) that the CSV could not hold.
void checkCell(const std::string& column, const std::string& cell) {
  if (cell.find_first_of(",\"\n\r") != std::string::npos) {
    throw InputError(column, "the session cell " + showValue(cell) + " contains a comma, quote or newline");
  }
}

/// The plan's own shape, fixed by the code that builds it (pairwisePlan, rankingPlan,
/// adaptivePlan): a wrong one is a programming error, not an input's.
void checkPlanShape(const SessionPlan& plan) {
  if (plan.rows_per_trial == 0) throw std::invalid_argument("runSession: rows_per_trial must be >= 1");
  if (plan.next_key && plan.rows_per_trial != 1) throw std::invalid_argument("runSession: adaptive trials are one row");
}

void checkPlanKey(const SessionPlan& plan, const std::vector<std::string>& key) {
  if (key.size() > plan.header.size()) throw std::invalid_argument("runSession: key longer than header");
  for (std::size_t k = 0; k < key.size(); ++k) checkCell(plan.header[k], key[k]);
}

struct FileCloser {
  void operator()(std::FILE* f) const { if (f) std::fclose(f); }
};

/// The key of trial t, from the static list or the adaptive procedure; nullopt past the end.
std::optional<std::vector<std::string>> keyOf(const SessionPlan& plan, std::size_t t) {
  if (plan.next_key) {
    auto key = plan.next_key(t);
    if (key) checkPlanKey(plan, *key);
    return key;
  }
  if (t >= plan.keys.size()) return std::nullopt;
  return plan.keys[t];
}

/// Reads what an earlier run left; returns the byte length of its complete trials.
std::size_t scanExisting(const SessionPlan& plan, const std::string& path, const std::string& text,
                         SessionStatus& status) {
  std::size_t pos = 0, line_no = 0, rows = 0, keep = 0;
  bool header_seen = false;
  std::optional<std::vector<std::string>> key;  // of the trial being read
  std::vector<std::vector<std::string>> trial_rows;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) {  // a torn line: the write it came from never completed
      ++status.dropped_rows;
      break;
    }
    const std::string line = text.substr(pos, end - pos);
    ++line_no;
    const std::string where = path + ":" + std::to_string(line_no);
    if (!header_seen) {
      if (line != joinCells(plan.header)) {
        throw InputError(where, "header '" + line + "' is not this session's '" + joinCells(plan.header) + "'");
      }
      header_seen = true;
      keep = end + 1;
    } else {
      const std::size_t trial = rows / plan.rows_per_trial;
      if (rows % plan.rows_per_trial == 0) key = keyOf(plan, trial);
      if (!key) {
        throw InputError(where, "more trials than the plan's " + std::to_string(trial) +
                                    (plan.next_key ? " (the adaptive procedure had ended)" : ""));
      }
      const auto cells = splitCells(line);
      if (cells.size() != plan.header.size()) {
        throw InputError(where, "expected " + std::to_string(plan.header.size()) + " cells, got " +
                                    std::to_string(cells.size()));
      }
      for (std::size_t k = 0; k < key->size(); ++k) {
        if (cells[k] != (*key)[k]) {
          throw InputError(where, "column '" + plan.header[k] + "' is '" + cells[k] + "' where the plan has '" +
                                      (*key)[k] + "': the file belongs to another session (seed, subjects, procedure)");
        }
      }
      trial_rows.push_back(cells);
      ++rows;
      if (rows % plan.rows_per_trial == 0) {
        keep = end + 1;
        if (plan.record) plan.record(trial_rows);
        trial_rows.clear();
      }
    }
    pos = end + 1;
  }
  status.resumed_trials = rows / plan.rows_per_trial;
  status.dropped_rows += rows % plan.rows_per_trial;
  return header_seen ? keep : 0;
}

}  // namespace

SessionStatus runSession(const SessionPlan& plan, const std::string& csv_path, const TrialResponder& respond) {
  checkPlanShape(plan);
  for (const auto& key : plan.keys) checkPlanKey(plan, key);
  SessionStatus status;
  std::size_t keep = 0;
  std::error_code ec;
  if (std::filesystem::exists(csv_path, ec)) {
    std::ifstream in(csv_path, std::ios::binary);
    if (!in) throw InputError(csv_path, "cannot read the session file");
    std::ostringstream text;
    text << in.rdbuf();
    keep = scanExisting(plan, csv_path, text.str(), status);
    if (keep < text.str().size()) {
      std::filesystem::resize_file(csv_path, keep, ec);
      if (ec) throw InputError(csv_path, "cannot cut the incomplete last trial: " + ec.message());
    }
  }
  std::unique_ptr<std::FILE, FileCloser> out(std::fopen(csv_path.c_str(), keep == 0 ? "wb" : "ab"));
  if (!out) throw InputError(csv_path, "cannot open the session file for writing");
  auto commit = [&](const std::string& chunk) {
    if (std::fwrite(chunk.data(), 1, chunk.size(), out.get()) != chunk.size() || std::fflush(out.get()) != 0) {
      throw InputError(csv_path, "write failed (disk full?)");
    }
    ::fsync(::fileno(out.get()));  // a trial answered is a trial kept, even across a power cut
  };
  if (keep == 0) commit(joinCells(plan.header) + "\n");

  for (std::size_t t = status.resumed_trials;; ++t) {
    const auto key = keyOf(plan, t);
    if (!key) break;
    const auto answer = respond(t);
    if (!answer) return status;  // interrupted: everything answered so far is on disk
    if (answer->size() != plan.rows_per_trial) throw std::logic_error("runSession: responder gave a wrong row count");
    std::string chunk;
    std::vector<std::vector<std::string>> rows;
    for (const auto& cells : *answer) {
      std::vector<std::string> row = *key;
      row.insert(row.end(), cells.begin(), cells.end());
      if (row.size() != plan.header.size()) throw std::logic_error("runSession: responder gave a wrong cell count");
      for (std::size_t k = key->size(); k < row.size(); ++k) checkCell(plan.header[k], row[k]);
      chunk += joinCells(row) + "\n";
      rows.push_back(std::move(row));
    }
    commit(chunk);  // one write per trial: a crash leaves whole trials and at most one torn one
    ++status.new_trials;
    if (plan.record) plan.record(rows);
  }
  status.complete = true;
  return status;
}

SessionPlan pairwisePlan(const std::vector<PairwiseTrial>& schedule) {
  SessionPlan plan;
  plan.header = {"trial", "subject", "repetition", "comparison", "standard_first", "response", "correct"};
  plan.rows_per_trial = 1;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const auto& t = schedule[i];
    plan.keys.push_back({std::to_string(i + 1), t.subject, std::to_string(t.repetition),
                         specimenLabel(t.comparison), t.standard_first ? "1" : "0"});
  }
  return plan;
}

SessionPlan rankingPlan(const std::vector<RankingTrial>& schedule) {
  SessionPlan plan;
  plan.header = {"trial", "subject", "repetition", "presentation", "specimen", "ranked_as"};
  plan.rows_per_trial = kSpecimenCount;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const auto& t = schedule[i];
    std::string order;
    for (int p = 0; p < kSpecimenCount; ++p) {
      if (p) order += '-';
      order += specimenLabel(t.presentation[p]);
    }
    plan.keys.push_back({std::to_string(i + 1), t.subject, std::to_string(t.repetition), order});
  }
  return plan;
}

std::mt19937_64 trialRng(std::uint64_t seed, std::size_t index) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(index >> 32)};
  return std::mt19937_64(seq);
}

TrialResponder pairwiseObserverResponder(const std::vector<PairwiseTrial>& schedule,
                                         const WeberObserver& observer, std::uint64_t seed, int standard) {
  return [schedule, observer, seed, standard](std::size_t i)
             -> std::optional<std::vector<std::vector<std::string>>> {
    auto rng = trialRng(seed, i);
    const int c = schedule.at(i).comparison;
    const bool correct = simulatePairwise(observer, c, standard, rng);
    const bool comparison_softer = observer.stiffness_N_per_m[c] < observer.stiffness_N_per_m[standard];
    const bool named_comparison = correct == comparison_softer;
    return std::vector<std::vector<std::string>>{
        {named_comparison ? "comparison" : "standard", correct ? "1" : "0"}};
  };
}

TrialResponder rankingObserverResponder(const std::vector<RankingTrial>& schedule,
                                        const WeberObserver& observer, std::uint64_t seed) {
  return [schedule, observer, seed](std::size_t i) -> std::optional<std::vector<std::vector<std::string>>> {
    auto rng = trialRng(seed, i);
    (void)schedule.at(i);
    const Ranking ranked_as = simulateRanking(observer, rng);
    std::vector<std::vector<std::string>> rows;
    for (int s = 0; s < kSpecimenCount; ++s) rows.push_back({specimenLabel(s), specimenLabel(ranked_as[s])});
    return rows;
  };
}

}  // namespace bioaware::psychophysics
