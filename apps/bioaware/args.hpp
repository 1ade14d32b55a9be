// Checked parsing of CLI values: comma-separated number lists and model names,
// with errors that name the option and the offending value (exit status 2).
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <utility>

#include "bioaware/core/error.hpp"

#include "bioaware/core/limits.hpp"

namespace bioaware::cli {

/// "1,2.5,-3" → vector; throws InputError("<option>[i]", ...) on a bad or non-finite
/// entry and InputError(option, ...) when `expected` >= 0 and the count differs.
Eigen::VectorXd parseNumberList(const std::string& text, const std::string& option, int expected = -1);

/// The file a model option names: a path, or a model name ("the_first_hand", "awas") found
/// through the model search path (bioaware/core/model_path.hpp); InputError(option, ...) if none.
std::string modelFile(const std::string& name_or_path, const std::string& option);

/// The same InputError about `option` instead of its field ("B1_kg_m2: ..." -> "--motor-inertia: ...").
InputError renamedInputError(const InputError& e, const std::string& option);
/// Runs `fn`; an InputError it throws about the library's own field (`field`) comes out naming
/// the CLI option instead ("bind: not an IP ..." -> "--bind: not an IP ..."): library messages
/// never name a flag, the command line always does.
template <class F>
decltype(auto) asOption(const std::string& option, const std::string& field, F&& fn) {
  try {
    return std::forward<F>(fn)();
  } catch (const InputError& e) {
    if (e.field() != field) throw;
    throw renamedInputError(e, option);
  }
}
/// asOption for several fields of one library call: `options` pairs each CLI option with the
/// library field it sets, {{"--motor-inertia", "B1_kg_m2"}, {"--truth", "truth"}}.
template <class F>
decltype(auto) asOptions(std::initializer_list<std::pair<const char*, const char*>> options, F&& fn) {
  try {
    return std::forward<F>(fn)();
  } catch (const InputError& e) {
    for (const auto& [option, field] : options) {
      if (e.field() == field) throw renamedInputError(e, option);
    }
    throw;
  }
}
/// Makes every numeric option of `app` and its subcommands refuse, as one-line
/// "--option: problem" errors (exit status 2), what CLI11 2.1 would otherwise take: an
/// integer beyond the 64-bit range (it saturates 99999999999999999999 to INT64_MAX), a
/// negative value for an unsigned option (it wraps -1 to 2^64 - 1), and a real beyond the
/// range of a double (1e999 would be infinity). runApp calls it once every option is added.
void checkNumericOptions(CLI::App& app);

/// The one-line message of a CLI11 parse error: "--subjects: beyond the 32-bit integer range
/// (...), got '4294967297'" for its "Could not convert: --subjects = 4294967297"; CLI11's own
/// text, on one line, for any other.
std::string parseErrorMessage(const CLI::ParseError& e, const CLI::App& app);

/// asOption for a library call that checks a request against limits (core/limits.hpp): a
/// refusal beyond them, `clamp` not given, says that --clamp would run at the nearest limit.
template <class F>
decltype(auto) asClampable(const std::string& option, const std::string& field, bool clamp, F&& fn) {
  try {
    return std::forward<F>(fn)();
  } catch (const BeyondLimitsError& e) {
    if (e.field() != field) throw;
    const std::string what = e.what();
    throw InputError(option, what.substr(std::min(what.size(), field.size() + 2)) +
                                 (clamp ? "" : "; --clamp runs at the nearest limit"));
  } catch (const InputError& e) {
    if (e.field() != field) throw;
    throw renamedInputError(e, option);
  }
}

}  // namespace bioaware::cli
