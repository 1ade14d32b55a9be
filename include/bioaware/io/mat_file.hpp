// MATLAB .mat files (libmatio): named double column vectors, the format a lab's MATLAB scripts
// read the recordings in.
#pragma once

#include <string>
#include <vector>

namespace bioaware::io {

/// Writes `columns` (same length each) as double column vectors named `names` into a MATLAB 5
/// .mat file. Throws InputError naming the path when it cannot be created or written, and
/// naming "columns" when the names and columns do not pair up.
void writeMat(const std::string& path, const std::vector<std::string>& names,
              const std::vector<std::vector<double>>& columns);

/// The double vector `name` of a .mat file. Throws InputError naming the path (unreadable) or
/// the variable (missing, not a double vector).
std::vector<double> readMatColumn(const std::string& path, const std::string& name);

/// One .mat at `path` whose column `names[i]` is the concatenation, in order, of that column of
/// every file of `parts` (the segments of a streamed recording); one column in memory at a time.
void concatenateMat(const std::vector<std::string>& parts, const std::string& path,
                    const std::vector<std::string>& names);

}  // namespace bioaware::io
