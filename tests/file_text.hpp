// Test helper: the whole content of a file, for comparing session files byte for byte.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace bioaware::test {

/// The file's bytes ("" when it cannot be read).
inline std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace bioaware::test
