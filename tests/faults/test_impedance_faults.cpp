// The impedance observers on the simulated AwAS through every fault kind: estimates finite,
// and back within the fault-free error band within impedanceRecoveryBound_s of the fault's
// end; the time-stamp resynchronization and the EKF's 1/I floor that make it so.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "alloc_count.hpp"
#include "impedance_faults.hpp"

namespace bioaware::faults {
namespace {

using impedance::ImpedanceObserver;
using impedance::ImpedanceSample;
using impedance::StepStatus;

FaultPlan planOf(FaultKind kind, double start = 4.0, double length = 0.5) {
  FaultPlan p;
  p.seed = 11;
  p.faults = {impedanceFault(kind, start, length)};
  return p;
}

TEST(ImpedanceFaults, EveryObserverStaysFiniteAndRecoversFromEveryFault) {
  for (auto c : {ImpedanceComponent::StiffnessObserver, ImpedanceComponent::LinkEkf, ImpedanceComponent::Decoupled}) {
    for (FaultKind kind : allFaultKinds()) {
      const auto r = runImpedanceUnderFaults(c, planOf(kind), 4.5);
      EXPECT_TRUE(r.finite) << toString(c) << " x " << toString(kind);
      EXPECT_LE(r.recovery_s, impedanceRecoveryBound_s(c)) << toString(c) << " x " << toString(kind) << ", band " << r.band;
      // The fault did reach the component: its errors differ from the fault-free run's.
      bool differs = false;
      for (std::size_t k = 0; k < r.error.size(); ++k) differs = differs || r.error[k] != r.error_ref[k];
      if (kind != FaultKind::ClockJump || c == ImpedanceComponent::Decoupled) {
        EXPECT_TRUE(differs) << toString(c) << " x " << toString(kind);
      }
    }
  }
}

TEST(ImpedanceFaults, CombinedObserverStaysFiniteButDivergesAfterAPerturbation) {
  // A documented limitation (docs/faults.md): (3.24) integrates Sigma with no correction, so a
  // wrong increment stays for good and the loop of fig. 3.3 amplifies it. Finite (the EKF's
  // 1/I floor) but not recovered; a clock jump alone (resynchronized) does not perturb it.
  for (FaultKind kind : allFaultKinds()) {
    const auto r = runImpedanceUnderFaults(ImpedanceComponent::Combined, planOf(kind), 4.5);
    EXPECT_TRUE(r.finite) << toString(kind);
    if (kind == FaultKind::ClockJump) {
      EXPECT_EQ(r.recovery_s, 0.0);
    }
    if (kind == FaultKind::Spike) {
      EXPECT_GT(r.recovery_s, impedanceRecoveryBound_s(ImpedanceComponent::Combined));
    }
  }
}

TEST(ImpedanceFaults, GapsAndClockJumpsResynchronizeTheDecoupledObserver) {
  // Dropped samples, a disconnect and a clock jump are seen in the time stamps: the windows
  // restart (counted) and the error is back in the band as soon as they are full again.
  for (FaultKind kind : {FaultKind::Drop, FaultKind::Disconnect, FaultKind::ClockJump, FaultKind::NaN}) {
    const auto r = runImpedanceUnderFaults(ImpedanceComponent::Decoupled, planOf(kind), 4.5);
    EXPECT_GE(r.resyncs, 1) << toString(kind);
    EXPECT_LE(r.recovery_s, 0.1) << toString(kind);
  }
}

/// The decoupled observer over 200 samples with 10 missing from the 100th and the clock 50 ms
/// back from the 150th: its step statuses, and the heap allocations the steps made.
struct GapRun {
  std::vector<StepStatus> status;
  long allocations = 0;
  int resyncs = 0;
};

GapRun runThroughAGapAndAClockJump(bool count) {
  impedance::ImpedanceObserverConfig c;
  c.derivative = {impedance::DerivativeKind::SavitzkyGolay, 5, 3};
  ImpedanceObserver obs(impedance::ObserverKind::Decoupled, c);
  std::vector<ImpedanceSample> log;
  for (int k = 0; k < 200; ++k) {
    const double t = k * 1e-3;
    log.push_back({t, 0.1 * std::sin(7 * t), 0.2 * std::sin(5 * t), 0.0, 0.3, 0.0, 0.5 * std::sin(7 * t), 0.0});
  }
  GapRun run;
  run.status.reserve(log.size());
  const auto steps = [&] {
    for (std::size_t k = 0; k < log.size(); ++k) {
      if (k >= 100 && k < 110) continue;  // 10 samples missing
      ImpedanceSample s = log[k];
      if (k >= 150) s.t_s -= 0.05;  // then the clock goes 50 ms back
      run.status.push_back(obs.step(s));
    }
  };
  if (count) run.allocations = test::countAllocations(steps);
  else steps();
  run.resyncs = obs.timeResyncs();
  return run;
}

TEST(ImpedanceFaults, ObserverReportsResync) {
  const GapRun run = runThroughAGapAndAClockJump(false);
  const auto& st = run.status;
  EXPECT_EQ(run.resyncs, 2);
  EXPECT_EQ(st[100], StepStatus::Resynchronized);       // the first sample after the gap
  for (int k = 101; k < 110; ++k) EXPECT_EQ(st[k], StepStatus::WarmingUp) << k;  // window of 11 refilling
  EXPECT_EQ(st[110], StepStatus::Ok);
  EXPECT_EQ(st[140], StepStatus::Resynchronized);       // sample 150, 50 ms back
}

TEST(ImpedanceFaults, ResyncingStepsStayAllocationFree) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  const GapRun run = runThroughAGapAndAClockJump(true);
  EXPECT_EQ(run.allocations, 0);
  EXPECT_EQ(run.resyncs, 2);
}

TEST(ImpedanceFaults, EkfInverseInertiaStaysPositiveOnAFrozenEncoder) {
  // Before the floor, a frozen q made 1/I negative and I, N NaN for about a second.
  impedance::LinkEkfConfig c;
  c.Q = Eigen::Vector4d(1e-10, 1e-6, 1e-6, 1e-6).asDiagonal();
  c.R = Eigen::Vector2d(1e-8, 1e-4).asDiagonal();
  c.P0 = Eigen::Vector4d(1.0, 1.0, 1e4, 1e4).asDiagonal();
  impedance::LinkEkf ekf(c, 1e-3), clean(c, 1e-3);
  const double I = 0.05, N = 0.3;
  double q = 0.0, dq = 0.0, x3_max = 0.0;
  bool floor_engaged = false;
  for (int k = 0; k < 8000; ++k) {
    const double t = k * 1e-3, u = 2.0 * std::sin(9 * t) + std::sin(23 * t);
    const bool frozen = k >= 2000 && k < 2500;
    ekf.step(u, frozen ? 0.0 : q, frozen ? 0.0 : dq);
    clean.step(u, q, dq);
    ASSERT_TRUE(std::isfinite(ekf.inertia()) || k < 10) << k;
    x3_max = std::max(x3_max, ekf.state()[2]);
    floor_engaged = floor_engaged || ekf.state()[2] == 1e-3 * x3_max;
    for (int j = 0; j < 10; ++j) {  // I q'' + N q' = u, fine Euler
      dq += 1e-4 * (u - N * dq) / I;
      q += 1e-4 * dq;
    }
  }
  EXPECT_TRUE(floor_engaged);  // what kept it finite
  // Recovered: as close to the truth as the run without the fault.
  EXPECT_NEAR(ekf.inertia(), clean.inertia(), 0.02 * I);
  EXPECT_NEAR(ekf.damping(), clean.damping(), 0.05 * N);
}

TEST(ImpedanceFaults, MatrixRows) {
  const auto rows = impedanceFaultMatrix(10.0);
  ASSERT_EQ(rows.size(), 4u * 7u);
  for (const auto& r : rows) std::cout << r.component << " x " << toString(r.fault) << ": " << r.detail << "\n";
  std::cout << matrixTable(rows);
  int survived = 0;
  for (const auto& r : rows) survived += r.survived;
  EXPECT_EQ(survived, 3 * 7 + 1);  // all but the combined observer (which survives the clock jump only)
}

}  // namespace
}  // namespace bioaware::faults

namespace bioaware::faults {
namespace {

TEST(ImpedanceFaults, APlanFileWithEveryFaultIsRiddenOutByTheDecoupledObserver) {
  // models/faults/vsa_sensors.yaml: all seven faults in one run (the last ends at 7 s, the
  // clock jump stays): finite throughout and back in the band within the bound after 7 s.
  const FaultPlan plan = loadFaultPlan(std::string(BIOAWARE_SOURCE_DIR) + "/models/faults/vsa_sensors.yaml");
  ASSERT_EQ(plan.faults.size(), 7u);
  const auto r = runImpedanceUnderFaults(ImpedanceComponent::Decoupled, plan, 7.0);
  EXPECT_TRUE(r.finite);
  EXPECT_LE(r.recovery_s, impedanceRecoveryBound_s(ImpedanceComponent::Decoupled));
  EXPECT_GE(r.resyncs, 3);
  std::cout << "all seven faults: recovered " << r.recovery_s << " s after the last, band " << r.band << "\n";
}

}  // namespace
}  // namespace bioaware::faults
