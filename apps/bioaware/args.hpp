// Checked parsing of CLI values: comma-separated number lists and model names,
// with errors that name the option and the offending value (exit status 2).
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>

#include "bioaware/core/error.hpp"

namespace bioaware::cli {

/// "1,2.5,-3" → vector; throws InputError("<option>[i]", ...) on a bad or non-finite
/// entry and InputError(option, ...) when `expected` >= 0 and the count differs.
Eigen::VectorXd parseNumberList(const std::string& text, const std::string& option, int expected = -1);

/// The file a model option names: a path, or a model name ("the_first_hand", "awas") found
/// through the model search path (bioaware/core/model_path.hpp); InputError(option, ...) if none.
std::string modelFile(const std::string& name_or_path, const std::string& option);

/// Runs `fn`; an InputError it throws about the library's own field (`field`) comes out naming
/// the CLI option instead ("bind: not an IP ..." -> "--bind: not an IP ..."): library messages
/// never name a flag, the command line always does.
template <class F>
decltype(auto) asOption(const std::string& option, const std::string& field, F&& fn) {
  try {
    return std::forward<F>(fn)();
  } catch (const InputError& e) {
    if (e.field() != field) throw;
    const std::string what = e.what();
    throw InputError(option, what.substr(std::min(what.size(), field.size() + 2)));
  }
}

}  // namespace bioaware::cli
