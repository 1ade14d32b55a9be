// Counts heap allocations made by a piece of code (malloc and friends are interposed in
// every test binary by tests/alloc_count.cpp), to prove a real-time step allocates nothing.
#pragma once

#include <functional>

namespace bioaware::test {

/// Total heap allocations (malloc, calloc, realloc, aligned variants, new) so far.
long allocationsSoFar();

/// Number of heap allocations made while running `fn`.
inline long countAllocations(const std::function<void()>& fn) {
  const long before = allocationsSoFar();
  fn();
  return allocationsSoFar() - before;
}

}  // namespace bioaware::test
