// Checked parsing of CLI values: comma-separated number lists and model names,
// with errors that name the option and the offending value (exit status 2).
#pragma once

#include <Eigen/Core>
#include <string>

#include "bioaware/core/limits.hpp"

namespace bioaware::cli {

/// "1,2.5,-3" → vector; throws InputError("<option>[i]", ...) on a bad or non-finite
/// entry and InputError(option, ...) when `expected` >= 0 and the count differs.
Eigen::VectorXd parseNumberList(const std::string& text, const std::string& option, int expected = -1);

/// The file a model option names: a path, or a model name ("the_first_hand", "awas") found
/// through the model search path (bioaware/core/model_path.hpp); InputError(option, ...) if none.
std::string modelFile(const std::string& name_or_path, const std::string& option);

/// A request a device or model can do is returned as is. One beyond `limits` is refused,
/// InputError(option, "stiffness 0.5 N/mm beyond the FYD's 0.0459–0.2034 N/mm; --clamp runs at
/// the nearest limit"), unless `clamp`: then the nearest limit is returned and stderr says so.
/// Never clamped silently.
double withinLimits(double value, const Limits& limits, bool clamp, const std::string& option,
                    const std::string& quantity, const std::string& unit, const std::string& owner);

}  // namespace bioaware::cli
