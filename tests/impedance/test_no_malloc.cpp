// Proof that an observer step allocates nothing: Eigen's runtime check and a malloc counter.
#define EIGEN_RUNTIME_NO_MALLOC
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <cstdlib>

#include "analytic_vsa.hpp"
#include "bioaware/impedance/impedance_observer.hpp"

extern "C" void* __libc_malloc(std::size_t);
namespace {
std::atomic<long> g_mallocs{0};
std::atomic<bool> g_counting{false};
}  // namespace
// Interposes glibc's malloc for this test binary: counts calls while g_counting is set.
extern "C" void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}

using namespace bioaware::impedance;

TEST(NoMalloc, ObserverStepsAllocateNothing) {
  const auto run = test::linearSpringRun([](double t) { return t < 0.5 ? 40.0 : 90.0; }, 1.0);
  for (auto kind : {ObserverKind::Decoupled, ObserverKind::Combined}) {
    for (auto deriv : {DerivativeKind::BackwardDifference, DerivativeKind::SavitzkyGolay}) {
      ImpedanceObserverConfig c;
      c.derivative = {deriv, 10, 3};
      c.stiffness.law = deriv == DerivativeKind::SavitzkyGolay ? StiffnessLaw::RecursiveLeastSquares : StiffnessLaw::Gradient;
      ImpedanceObserver obs(kind, c);
      g_mallocs = 0;
      g_counting = true;
      Eigen::internal::set_is_malloc_allowed(false);
      for (const auto& s : run.log) obs.step(s);
      ImpedanceSample bad = run.log.back();
      bad.q_rad = std::nan("");
      obs.step(bad);
      Eigen::internal::set_is_malloc_allowed(true);
      g_counting = false;
      EXPECT_EQ(g_mallocs.load(), 0);
    }
  }
  // The counter works: an allocation while counting is seen.
  g_mallocs = 0;
  g_counting = true;
  void* p = std::malloc(64);
  g_counting = false;
  std::free(p);
  EXPECT_EQ(g_mallocs.load(), 1);
}
