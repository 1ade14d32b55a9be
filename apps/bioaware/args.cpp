// Checked parsing of CLI values.
#include "args.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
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

namespace {

enum class NumberKind { None, Signed, Unsigned, Real };

/// The kind of value CLI11 converts an option's text to, from its type name ("INT",
/// "UINT", "FLOAT", each maybe followed by ":" and a validator's description).
NumberKind numberKind(const CLI::Option& option) {
  const std::string type = option.get_type_name();
  const std::string head = type.substr(0, type.find(':'));
  if (head == "INT") return NumberKind::Signed;
  if (head == "UINT") return NumberKind::Unsigned;
  if (head == "FLOAT") return NumberKind::Real;
  return NumberKind::None;
}

/// True when all of `text` is an integer as CLI11 reads one (strtoll's base 0: decimal, 0x
/// hex, 0 octal); `overflow` then says whether it lies beyond the 64-bit range.
bool integerText(const std::string& text, bool is_unsigned, bool& overflow) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  if (is_unsigned) (void)std::strtoull(text.c_str(), &end, 0);
  else (void)std::strtoll(text.c_str(), &end, 0);
  overflow = errno == ERANGE;
  return end == text.c_str() + text.size();
}

/// The refusal of a value CLI11 would take wrongly ("" when it may go on to CLI11's conversion).
std::string numericProblem(NumberKind kind, const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  const bool negative = begin != std::string::npos && text[begin] == '-';
  bool overflow = false;
  switch (kind) {
    case NumberKind::Signed:
      if (integerText(text, false, overflow) && overflow) {
        return "beyond the 64-bit integer range (" + std::to_string(INT64_MIN) + ".." + std::to_string(INT64_MAX) +
               "), got " + showValue(text);
      }
      return "";
    case NumberKind::Unsigned:
      if (negative && integerText(text, true, overflow)) return "must be >= 0, got " + showValue(text);
      if (integerText(text, true, overflow) && overflow) {
        return "beyond the unsigned 64-bit integer range (0.." + std::to_string(UINT64_MAX) + "), got " +
               showValue(text);
      }
      return "";
    case NumberKind::Real: {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() + text.size() && errno == ERANGE && std::isinf(v)) {
        return "beyond the range of a double (+/-1.8e308), got " + showValue(text);
      }
      return "";
    }
    case NumberKind::None:
      return "";
  }
  return "";
}

void checkNumericOptionsOf(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const NumberKind kind = numberKind(*option);
    if (kind == NumberKind::None) continue;
    // No description: the option's type in --help stays CLI11's own.
    option->check(CLI::Validator([kind](std::string& text) { return numericProblem(kind, text); }, ""));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) checkNumericOptionsOf(*sub);
}

/// The option `name` of the command being parsed: searched from the deepest subcommand the
/// command line selected up to the app (an option name such as --seed recurs in several
/// subcommands, with different types).
const CLI::Option* findOption(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands())  // the selected ones
    if (const CLI::Option* o = findOption(*sub, name)) return o;
  for (const CLI::Option* option : app.get_options())
    if (option->get_name() == name) return option;
  return nullptr;
}

std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

void checkNumericOptions(CLI::App& app) { checkNumericOptionsOf(app); }

std::string parseErrorMessage(const CLI::ParseError& e, const CLI::App& app) {
  const std::string what = e.what();
  const std::string prefix = "Could not convert: ";
  const auto equals = what.find(" = ");
  if (what.rfind(prefix, 0) != 0 || equals == std::string::npos) return oneLine(what);
  const std::string name = what.substr(prefix.size(), equals - prefix.size());
  const std::string value = what.substr(equals + 3);
  const CLI::Option* option = findOption(app, name);
  const NumberKind kind = option ? numberKind(*option) : NumberKind::None;
  bool overflow = false;
  std::string problem;
  if (kind == NumberKind::Signed || kind == NumberKind::Unsigned) {
    // An integer the 64-bit check let through but CLI11 could not store: the option is a
    // 32-bit one.
    problem = integerText(value, kind == NumberKind::Unsigned, overflow)
                  ? (kind == NumberKind::Signed ? "beyond the 32-bit integer range (-2147483648..2147483647)"
                                                : "beyond the unsigned 32-bit integer range (0..4294967295)")
                  : "expected an integer";
  } else if (kind == NumberKind::Real) {
    problem = "expected a number";
  } else {
    problem = "cannot be read";
  }
  return oneLine(name + ": " + problem + ", got " + showValue(value));
}

std::string modelFile(const std::string& name_or_path, const std::string& option) {
  return findModel(name_or_path, option).string();
}

}  // namespace bioaware::cli
