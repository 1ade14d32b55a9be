// The report's index.html and the summary it opens with (internal to the reproduce library).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bioaware/reproduce/report.hpp"

namespace bioaware::reproduce {

/// Counts of the figures by kind and verdict, overall and per section, and the figures not
/// reproduced with their explanations: results.json's "summary".
Json summarizeFigures(const Json& figures);

/// Writes dir/index.html: the summary, then one section per chapter with its regimes, its
/// rows and, beside them, the plots that illustrate them (Plot::figures).
void writeReportHtml(const Json& results, const std::vector<std::pair<std::string, Plot>>& plots,
                     const std::filesystem::path& dir);

}  // namespace bioaware::reproduce
