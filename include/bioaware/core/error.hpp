// The one error type of bioaware's boundaries (files, CLI, packets): it names the field
// and the offending value, so a user can find and fix the input without reading code.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace bioaware {

/// Bad input at a boundary. `field()` is a path such as
/// "models/hands/x.yaml: fingers[1].dh[2].a_m"; what() is "<field>: <problem>".
/// The CLI maps it to exit status 2.
class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& problem)
      : std::runtime_error(field + ": " + problem), field_(std::move(field)) {}
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

/// Text of a value as it should appear in an error message ("nan", "-0.5", "'abc'").
template <class T>
std::string showValue(const T& value) {
  std::ostringstream out;
  if constexpr (std::is_convertible_v<T, std::string>) {
    out << '\'' << std::string(value) << '\'';
  } else {
    out.precision(17);
    out << value;
  }
  return out.str();
}

}  // namespace bioaware
