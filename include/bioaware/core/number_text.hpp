// Numbers as text to a given count of significant digits (printf's %.Ng): the one formatter of
// messages, tables and written files, so that a value reads the same wherever it appears.
#pragma once

#include <string>

namespace bioaware {

/// `v` to `digits` significant digits (1..17; 17 reads back as the same double), shortest form
/// (%g: no trailing zeros, exponent only when large or small); every NaN is "nan".
std::string significant(double v, int digits);

}  // namespace bioaware
