// Reading response files (the CLI's and the session runner's CSVs) into trials, checking every
// cell: errors name the file, the line and the column with the offending value.
#pragma once

#include <string>
#include <vector>

#include "bioaware/psychophysics/pairwise.hpp"
#include "bioaware/psychophysics/ranking.hpp"

namespace bioaware {
class CsvTable;
}

namespace bioaware::psychophysics {

/// Columns subject, repetition (integer >= 1), comparison (SS1..SS5 or 1..5), correct (0|1);
/// others ignored. Throws InputError.
std::vector<PairwiseTrial> readPairwiseResponses(const std::string& path);
std::vector<PairwiseTrial> pairwiseResponses(const CsvTable& table);

/// Columns subject, repetition, specimen, ranked_as (SS1..SS5 or 1..5): the rows of one
/// (subject, repetition) form one ranking, which must name every specimen and every rank once.
std::vector<RankingTrial> readRankingResponses(const std::string& path);
std::vector<RankingTrial> rankingResponses(const CsvTable& table);

}  // namespace bioaware::psychophysics
