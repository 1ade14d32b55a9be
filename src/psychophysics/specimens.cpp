// Labels of the specimens SS1-SS5.
#include "bioaware/psychophysics/specimens.hpp"

#include <cctype>

namespace bioaware::psychophysics {

std::string specimenLabel(int index) { return "SS" + std::to_string(index + 1); }

std::optional<int> parseSpecimen(const std::string& text) {
  std::string digits = text;
  if (digits.size() >= 2 && std::toupper(static_cast<unsigned char>(digits[0])) == 'S' &&
      std::toupper(static_cast<unsigned char>(digits[1])) == 'S') {
    digits = digits.substr(2);
  }
  if (digits.size() != 1 || digits[0] < '1' || digits[0] > '0' + kSpecimenCount) return std::nullopt;
  return digits[0] - '1';
}

}  // namespace bioaware::psychophysics
