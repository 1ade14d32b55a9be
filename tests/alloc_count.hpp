// Counts heap allocations made by a piece of code (malloc and friends are interposed in
// every test binary by tests/alloc_count.cpp), to prove a real-time step allocates nothing.
#pragma once

#include <functional>

namespace bioaware::test {

/// False in the sanitizer build (BIOAWARE_SANITIZE): ASan owns malloc, so the interposer of
/// alloc_count.cpp is compiled out there and allocation counts are unavailable.
#ifdef BIOAWARE_SANITIZE
inline constexpr bool kAllocationCounting = false;
#else
inline constexpr bool kAllocationCounting = true;
#endif

/// Total heap allocations (malloc, calloc, realloc, aligned variants, new) so far. In the
/// sanitizer build it records a test failure: a count there would be 0 whatever the code does.
long allocationsSoFar();

/// Number of heap allocations made while running `fn`.
inline long countAllocations(const std::function<void()>& fn) {
  if (!kAllocationCounting) {  // one failure per count, not one per reading
    allocationsSoFar();
    fn();
    return 0;
  }
  const long before = allocationsSoFar();
  fn();
  return allocationsSoFar() - before;
}

}  // namespace bioaware::test

/// First statement of a test (or just before its counts) that needs allocation counting:
/// skips the rest under the sanitizer build, with the reason; the normal build runs it.
#define BIOAWARE_REQUIRE_ALLOC_COUNT()                                                      \
  if (!::bioaware::test::kAllocationCounting)                                               \
  GTEST_SKIP() << "allocation counting is compiled out under AddressSanitizer (it owns "   \
                  "malloc); this check runs in the normal build"

