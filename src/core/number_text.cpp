// significant(): printf's %.Ng with the digits clamped and one spelling of NaN.
#include "bioaware/core/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bioaware {

std::string significant(double v, int digits) {
  if (std::isnan(v)) return "nan";  // printf may write "-nan"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", std::clamp(digits, 1, 17), v);
  return buf;
}

}  // namespace bioaware
