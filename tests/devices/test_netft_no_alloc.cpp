// NetFtClient::read allocates nothing: counted by a replaced global operator new on this thread.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "alloc_count.hpp"

#include "bioaware/devices/netft.hpp"
#include "bioaware/devices/netft_fake_server.hpp"

namespace {
thread_local long g_allocations = 0;
}

#ifndef BIOAWARE_SANITIZE  // ASan replaces operator new itself (BIOAWARE_REQUIRE_ALLOC_COUNT skips)

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

using namespace bioaware::devices;

TEST(NetFtNoAlloc, ReadAllocatesNothing) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  FakeNetFtServer server([](std::uint32_t k) { return Eigen::Matrix<double, 6, 1>::Constant(0.001 * k); }, 1e6, 1e6,
                         {}, 3);
  NetFtConfig c;
  c.host = "127.0.0.1";
  c.port = server.port();
  c.timeout_s = 0.5;
  NetFtClient client(c);
  ASSERT_TRUE(client.startStreaming(30, true));
  NetFtSample s;
  int n = 0;
  const long before = g_allocations;
  while (n < 30 && client.read(s) == ReadStatus::Ok) ++n;
  const long allocations = g_allocations - before;
  EXPECT_EQ(n, 30);
  EXPECT_EQ(allocations, 0);
}
