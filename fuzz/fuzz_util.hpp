// What every fuzz target asserts: bad input raises only bioaware::InputError (any other
// exception, or a non-finite value in an accepted result, aborts so libFuzzer reports it).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "bioaware/core/error.hpp"
#include "bioaware/core/json.hpp"

namespace bioaware::fuzz {

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz: %s\n", what.c_str());
  std::abort();
}

inline void require(bool ok, const std::string& what) {
  if (!ok) fail("violated: " + what);
}

inline void requireFinite(double x, const std::string& what) {
  if (!std::isfinite(x)) fail(what + " is not finite: " + showValue(x));
}

template <class Derived>
void requireFinite(const Eigen::DenseBase<Derived>& m, const std::string& what) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) requireFinite(double(m(i, j)), what);
}

/// Every number of an accepted JSON result is finite (toJson writes NaN/Inf as null).
inline void requireFiniteJson(const Json& j, const std::string& what) {
  if (j.is_number_float()) requireFinite(j.get<double>(), what);
  if (j.is_structured())
    for (const auto& e : j) requireFiniteJson(e, what);
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `fn`; InputError is the expected answer to bad input, anything else is a bug.
template <class Fn>
void guard(const char* target, Fn&& fn) {
  try {
    fn();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    fail(std::string(target) + ": " + typeid(e).name() + " escaped instead of InputError: " + e.what());
  } catch (...) {
    fail(std::string(target) + ": a non-std exception escaped");
  }
}

}  // namespace bioaware::fuzz
