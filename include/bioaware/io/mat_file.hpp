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

}  // namespace bioaware::io
