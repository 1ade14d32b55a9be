// Interposes glibc's allocator in a test binary and counts every call (alloc_count.hpp).
// Unlike EIGEN_RUNTIME_NO_MALLOC, this also works in Release builds and sees every
// allocation of the library, Eigen or not.
#include "alloc_count.hpp"

#include <atomic>
#include <cstddef>

#ifndef BIOAWARE_SANITIZE  // ASan interposes malloc itself: no second interposer there

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

namespace {
std::atomic<long> g_allocations{0};
}

extern "C" {
void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* p = __libc_memalign(alignment, n);
  if (!p) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}

namespace bioaware::test {
long allocationsSoFar() { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace bioaware::test

#else

#include <gtest/gtest.h>

namespace bioaware::test {
// Unavailable: a test that counts without BIOAWARE_REQUIRE_ALLOC_COUNT() would pass here
// vacuously (0 == 0), so it fails instead and names the missing requirement.
long allocationsSoFar() {
  ADD_FAILURE() << "allocation counting is compiled out under AddressSanitizer: this test must call "
                   "BIOAWARE_REQUIRE_ALLOC_COUNT() before it counts";
  return 0;
}
}  // namespace bioaware::test

#endif
