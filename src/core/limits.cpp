// The wording of a request beyond a device's limits.
#include "bioaware/core/limits.hpp"

#include <cmath>

#include "bioaware/core/error.hpp"
#include "bioaware/core/number_text.hpp"

namespace bioaware {
namespace {
std::string shortNumber(double v) { return significant(v, 4); }
}  // namespace

std::string beyondLimits(const std::string& quantity, double value, const Limits& limits, const std::string& unit,
                         const std::string& owner) {
  const std::string u = unit.empty() ? "" : " " + unit;
  return quantity + " " + shortNumber(value) + u + " beyond " + owner + "'s " + shortNumber(limits.lo) + "\xE2\x80\x93" +
         shortNumber(limits.hi) + u;
}

double withinLimits(double value, const Limits& limits, bool clamp, bool& clamped, const std::string& field,
                    const std::string& quantity, const std::string& unit, const std::string& owner) {
  clamped = false;
  if (!std::isfinite(value)) throw InputError(field, quantity + " must be a finite number, got " + showValue(value));
  if (limits.contains(value)) return value;
  if (!clamp) throw BeyondLimitsError(field, beyondLimits(quantity, value, limits, unit, owner));
  clamped = true;
  return limits.clamp(value);
}

}  // namespace bioaware
