// Loading tables 4.2-4.4 and reconstructing their trials.
#include "bioaware/psychophysics/thesis_tables.hpp"

#include <cmath>
#include <cstdio>

#include "bioaware/core/error.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/core/yaml.hpp"

namespace bioaware::psychophysics {

std::string defaultThesisRankingTablesPath() {
  return findModel("psychophysics/thesis_ranking_tables.yaml").string();
}

std::vector<ThesisRankingTable> loadThesisRankingTables(const std::string& path) {
  const auto root = yaml::loadFile(path);
  const auto tables = root["tables"];
  std::vector<ThesisRankingTable> out;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const auto t = tables[i];
    ThesisRankingTable table;
    table.id = t["id"].asString();
    table.condition = t["condition"].asString();
    table.subjects = t["subjects"].asInt();
    table.repetitions = t["repetitions"].asInt();
    if (table.subjects < 1) throw InputError(t["subjects"].path, "must be >= 1");
    if (table.repetitions < 1) throw InputError(t["repetitions"].path, "must be >= 1");
    const Eigen::MatrixXd m = t["confusion"].asMatrix(kSpecimenCount, kSpecimenCount);
    for (int r = 0; r < kSpecimenCount; ++r) {
      for (int c = 0; c < kSpecimenCount; ++c) {
        if (m(r, c) < 0 || m(r, c) != std::floor(m(r, c)) || m(r, c) > 1e6) {
          throw InputError(t["confusion"][static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].path,
                           "a count must be an integer in 0..1000000, got " + showValue(m(r, c)));
        }
        table.confusion(r, c) = static_cast<int>(m(r, c));
      }
    }
    // The matrix must decompose into subjects x repetitions rankings; rankingsFromConfusion's
    // message says why not, placed at the matrix in the file.
    std::size_t rankings = 0;
    try {
      rankings = rankingsFromConfusion(table.confusion).size();
    } catch (const InputError& e) {
      const std::string what = e.what();
      throw InputError(t["confusion"].path, what.substr(std::min(what.size(), e.field().size() + 2)));
    }
    if (static_cast<long long>(rankings) != static_cast<long long>(table.subjects) * table.repetitions) {
      throw InputError(t["confusion"].path, "holds " + std::to_string(rankings) + " rankings, not subjects x repetitions = " +
                                                std::to_string(static_cast<long long>(table.subjects) * table.repetitions));
    }
    const Eigen::VectorXd rel = t["stated_relative_accuracy_percent"].asVector(kSpecimenCount);
    for (int k = 0; k < kSpecimenCount; ++k) table.stated_relative_percent[k] = rel(k);
    table.stated_total_percent = t["stated_total_accuracy_percent"].asDouble();
    out.push_back(table);
  }
  return out;
}

std::vector<RankingTrial> reconstructRankingTrials(const ThesisRankingTable& table) {
  const auto rankings = rankingsFromConfusion(table.confusion);
  std::vector<RankingTrial> trials;
  for (std::size_t k = 0; k < rankings.size(); ++k) {
    RankingTrial t;
    char subject[16];
    std::snprintf(subject, sizeof subject, "S%02d", static_cast<int>(k) / table.repetitions + 1);
    t.subject = subject;
    t.repetition = static_cast<int>(k) % table.repetitions + 1;
    t.ranked_as = rankings[k];
    trials.push_back(t);
  }
  return trials;
}

double percentAsPrinted(double fraction) { return std::floor(100.0 * fraction + 1e-9); }

}  // namespace bioaware::psychophysics
