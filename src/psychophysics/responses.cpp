// Response files: checked reading of the pairwise and ranking CSVs.
#include "bioaware/psychophysics/responses.hpp"

#include <cmath>
#include <map>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"

namespace bioaware::psychophysics {
namespace {

std::string where(const CsvTable& t, std::size_t row) { return t.source() + ":" + std::to_string(t.line(row)); }

std::string subjectCell(const CsvTable& t, std::size_t row, std::size_t col) {
  const std::string& s = t.text(row, col);
  if (s.empty()) throw InputError(where(t, row), "column 'subject': empty cell");
  return s;
}

int repetitionCell(const CsvTable& t, std::size_t row, std::size_t col) {
  const double v = t.number(row, col);
  if (v < 1 || v != std::floor(v) || v > 1e6) {
    throw InputError(where(t, row), "column 'repetition': expected an integer >= 1, got '" + t.text(row, col) + "'");
  }
  return static_cast<int>(v);
}

int specimenCell(const CsvTable& t, std::size_t row, std::size_t col) {
  const auto s = parseSpecimen(t.text(row, col));
  if (!s) {
    throw InputError(where(t, row), "column '" + t.header()[col] + "': expected SS1..SS5 (or 1..5), got '" +
                                        t.text(row, col) + "'");
  }
  return *s;
}

}  // namespace

std::vector<PairwiseTrial> pairwiseResponses(const CsvTable& t) {
  const std::size_t subject = t.column("subject"), repetition = t.column("repetition"),
                    comparison = t.column("comparison"), correct = t.column("correct");
  std::vector<PairwiseTrial> out;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    PairwiseTrial trial;
    trial.subject = subjectCell(t, r, subject);
    trial.repetition = repetitionCell(t, r, repetition);
    trial.comparison = specimenCell(t, r, comparison);
    const std::string& c = t.text(r, correct);
    if (c != "0" && c != "1") {
      throw InputError(where(t, r), "column 'correct': expected 0 or 1, got '" + c + "'");
    }
    trial.correct = c == "1";
    out.push_back(trial);
  }
  if (out.empty()) throw InputError(t.source(), "no responses (only a header)");
  return out;
}

std::vector<PairwiseTrial> readPairwiseResponses(const std::string& path) {
  return pairwiseResponses(CsvTable::read(path));
}

std::vector<RankingTrial> rankingResponses(const CsvTable& t) {
  const std::size_t subject = t.column("subject"), repetition = t.column("repetition"),
                    specimen = t.column("specimen"), ranked_as = t.column("ranked_as");
  struct Group {
    RankingTrial trial;
    std::array<std::size_t, kSpecimenCount> line_of_specimen{}, line_of_rank{};
    std::size_t first_line = 0;
  };
  std::map<std::pair<std::string, int>, std::size_t> index;
  std::vector<Group> groups;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string s = subjectCell(t, r, subject);
    const int rep = repetitionCell(t, r, repetition);
    const int sp = specimenCell(t, r, specimen);
    const int rank = specimenCell(t, r, ranked_as);
    auto [it, added] = index.try_emplace({s, rep}, groups.size());
    if (added) {
      Group g;
      g.trial.subject = s;
      g.trial.repetition = rep;
      g.trial.ranked_as.fill(-1);
      g.first_line = t.line(r);
      groups.push_back(g);
    }
    Group& g = groups[it->second];
    const std::string ranking = "ranking subject '" + s + "' repetition " + std::to_string(rep);
    if (g.line_of_specimen[sp]) {
      throw InputError(where(t, r), "column 'specimen': " + specimenLabel(sp) + " appears twice in " + ranking +
                                        " (first on line " + std::to_string(g.line_of_specimen[sp]) + ")");
    }
    if (g.line_of_rank[rank]) {
      throw InputError(where(t, r), "column 'ranked_as': " + specimenLabel(rank) + " given twice in " + ranking +
                                        " (first on line " + std::to_string(g.line_of_rank[rank]) + ")");
    }
    g.line_of_specimen[sp] = t.line(r);
    g.line_of_rank[rank] = t.line(r);
    g.trial.ranked_as[sp] = rank;
  }
  std::vector<RankingTrial> out;
  for (const auto& g : groups) {
    for (int i = 0; i < kSpecimenCount; ++i) {
      if (!g.line_of_specimen[i]) {
        throw InputError(t.source() + ":" + std::to_string(g.first_line),
                         "column 'specimen': ranking subject '" + g.trial.subject + "' repetition " +
                             std::to_string(g.trial.repetition) + " has no row for " + specimenLabel(i));
      }
    }
    out.push_back(g.trial);
  }
  if (out.empty()) throw InputError(t.source(), "no responses (only a header)");
  return out;
}

std::vector<RankingTrial> readRankingResponses(const std::string& path) {
  return rankingResponses(CsvTable::read(path));
}

}  // namespace bioaware::psychophysics
