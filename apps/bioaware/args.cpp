// Checked parsing of CLI values.
#include "args.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "bioaware/core/error.hpp"
#include "bioaware/core/model_path.hpp"

namespace bioaware::cli {

Eigen::VectorXd parseNumberList(const std::string& text, const std::string& option, int expected) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    const std::string field = option + "[" + std::to_string(values.size()) + "]";
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0') throw InputError(field, "expected a number, got '" + item + "'");
    if (!std::isfinite(v)) throw InputError(field, "must be finite, got '" + item + "'");
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (expected >= 0 && static_cast<int>(values.size()) != expected) {
    throw InputError(option, "expected " + std::to_string(expected) + " comma-separated numbers, got " +
                                 std::to_string(values.size()) + " ('" + text + "')");
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

InputError renamedInputError(const InputError& e, const std::string& option) {
  const std::string what = e.what();
  return InputError(option, what.substr(std::min(what.size(), e.field().size() + 2)));
}

std::string modelFile(const std::string& name_or_path, const std::string& option) {
  return findModel(name_or_path, option).string();
}

}  // namespace bioaware::cli
