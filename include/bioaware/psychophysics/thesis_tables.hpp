// The ranking tables 4.2-4.4 of the thesis as data (models/psychophysics/), and the per-trial
// rankings reconstructed from them so the statistics can be recomputed from trials.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "bioaware/psychophysics/ranking.hpp"

namespace bioaware::psychophysics {

struct ThesisRankingTable {
  std::string id;         ///< "tab4.2"
  std::string condition;  ///< "casr", "fyd", "fyd_vr"
  int subjects = 0;
  int repetitions = 0;
  ConfusionMatrix confusion = ConfusionMatrix::Zero();
  std::array<double, kSpecimenCount> stated_relative_percent{};  ///< as printed (for comparison only)
  double stated_total_percent = 0.0;
};

/// Reads the tables file; InputError names the field (counts must be integers >= 0, and the
/// matrix must decompose into subjects x repetitions rankings).
std::vector<ThesisRankingTable> loadThesisRankingTables(const std::string& path);

/// The default file in the source tree.
std::string defaultThesisRankingTablesPath();

/// subjects x repetitions ranking trials whose confusion matrix is the table's: the rankings
/// of rankingsFromConfusion handed out subject by subject ("S01" repetitions 1..R, "S02", ...)
/// with presentation order SS1..SS5 (the thesis does not report who gave which ranking, nor
/// the presentation orders; any assignment gives the same table).
std::vector<RankingTrial> reconstructRankingTrials(const ThesisRankingTable& table);

/// The thesis prints percentages truncated to an integer (17/30 = 56.7% is printed 56%,
/// 20/30 = 66.7% is printed 66%): floor(100 x + 1e-9), to compare at the thesis's precision.
double percentAsPrinted(double fraction);

}  // namespace bioaware::psychophysics
