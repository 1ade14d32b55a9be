// Whole-file reading for the boundary's readers (CSV, YAML), with the directory named as such.
#include "bioaware/core/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bioaware/core/error.hpp"

namespace bioaware {

void checkReadableFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (path.empty()) throw InputError("path", "empty file name");
  // std::ifstream opens a directory on Linux and then reads nothing: the reader would say
  // "empty file", which sends the user looking inside a file that is not there.
  if (fs::is_directory(status)) throw InputError(path, "is a directory, not a file");
  if (!fs::exists(status)) throw InputError(path, "cannot open the file: no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
}

std::string readTextFile(const std::string& path) {
  checkReadableFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "cannot read the file");
  return text.str();
}

}  // namespace bioaware
