// Checked parsing of CLI values: comma-separated number lists and the default model path,
// with errors that name the option and the offending value (exit status 2).
#pragma once

#include <Eigen/Core>
#include <string>

namespace bioaware::cli {

/// "1,2.5,-3" → vector; throws InputError("<option>[i]", ...) on a bad or non-finite
/// entry and InputError(option, ...) when `expected` >= 0 and the count differs.
Eigen::VectorXd parseNumberList(const std::string& text, const std::string& option, int expected = -1);

/// A file under the source tree's models/ folder, e.g. "hands/the_first_hand.yaml".
std::string defaultModelPath(const std::string& relative);

}  // namespace bioaware::cli
