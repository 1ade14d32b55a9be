// Proof that an observer step allocates nothing, counted by the malloc interposer of
// tests/alloc_count.cpp (which has its own test that it sees allocations).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "alloc_count.hpp"
#include "analytic_vsa.hpp"
#include "bioaware/impedance/impedance_observer.hpp"

using namespace bioaware::impedance;

TEST(NoMalloc, ObserverStepsAllocateNothing) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  const auto run = test::linearSpringRun([](double t) { return t < 0.5 ? 40.0 : 90.0; }, 1.0);
  for (auto kind : {ObserverKind::Decoupled, ObserverKind::Combined}) {
    for (auto deriv : {DerivativeKind::BackwardDifference, DerivativeKind::SavitzkyGolay}) {
      ImpedanceObserverConfig c;
      c.derivative = {deriv, 10, 3};
      c.stiffness.law = deriv == DerivativeKind::SavitzkyGolay ? StiffnessLaw::RecursiveLeastSquares : StiffnessLaw::Gradient;
      ImpedanceObserver obs(kind, c);
      ImpedanceSample bad = run.log.back();
      bad.q_rad = std::nan("");
      const long allocations = bioaware::test::countAllocations([&] {
        for (const auto& s : run.log) obs.step(s);
        obs.step(bad);
      });
      EXPECT_EQ(allocations, 0);
    }
  }
}
