// What `impedance observe` checks: the sample time and angle units of a log, estimates that
// cannot be physical (a wrong motor inertia), gaps skipped with the state held, the scoring
// against a truth file equal to the reproduce report's, and runs refused by their memory.
#include "bioaware/impedance/plausibility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bioaware/core/model_path.hpp"
#include "bioaware/core/stop.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::impedance;

namespace {

VsaExperiment awas() { return loadVsaExperiment(findModel("vsa/awas.yaml").string()); }

SimulatedRun shortRun(const VsaExperiment& e, double duration_s) {
  SimulationConfig c = e.simulation;
  c.duration_s = duration_s;
  return simulate(e.model, c);
}

bool mentions(const Plausibility& p, const std::string& text) {
  for (const auto& w : p.warnings) if (w.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(Plausibility, AGoodLogAndItsEstimatesPass) {
  const auto e = awas();
  const auto run = shortRun(e, 4.0);
  Plausibility p;
  checkLog(run.log, e.simulation.sample_time_s, p);
  checkEstimates(runObserver(ObserverKind::Decoupled, e.improved, run.log), p);
  EXPECT_TRUE(p.warnings.empty()) << p.warnings.front();
  EXPECT_FALSE(p.certainly_wrong);
}

TEST(Plausibility, MillisecondsAndDegreesAreNamed) {
  const auto e = awas();
  auto log = shortRun(e, 1.0).log;
  for (auto& s : log) {
    s.t_s *= 1e3;  // t_s written in ms
    s.q_rad *= 180.0 / 3.14159265358979323846;
    s.q_rad += 30.0;  // a link that swings around 30 degrees
  }
  Plausibility p;
  checkLog(log, 1.0, p);
  EXPECT_TRUE(mentions(p, "milliseconds")) << ::testing::PrintToString(p.warnings);
  EXPECT_TRUE(mentions(p, "q_rad reaches")) << ::testing::PrintToString(p.warnings);
  EXPECT_FALSE(mentions(p, "theta1_rad"));
}

TEST(Plausibility, AWrongMotorInertiaIsCertainlyWrong) {
  const auto e = awas();
  const auto run = shortRun(e, 4.0);
  // B1 far above the model's: the motor equation's torque balance (3.10) attributes the
  // difference to the spring, and the link dynamics come out with a negative inertia.
  auto config = e.improved;
  config.spring_torque = SpringTorqueSource::MotorEquation;  // the CLI's default: Sigma from (3.10)
  config.B1_kg_m2 = 20.0 * e.model.B1_kg_m2;
  Plausibility p;
  double bad[2] = {0, 0};
  checkEstimates(runObserver(ObserverKind::Decoupled, config, run.log), p, bad);
  EXPECT_TRUE(p.certainly_wrong) << "stiffness bad " << bad[0] << ", inertia bad " << bad[1];
  EXPECT_NE(p.wrong_reason.find("motor inertia"), std::string::npos);
}

TEST(Plausibility, GapsAreSkippedHoldingTheState) {
  const auto e = awas();
  auto run = shortRun(e, 4.0);
  const auto clean = runObserver(ObserverKind::Decoupled, e.improved, run.log);
  for (std::size_t k = 2000; k < 2300; ++k) run.log[k].tau_spring_Nm = std::nan("");  // a 0.3 s NaN fault
  const auto gappy = runObserver(ObserverKind::Decoupled, e.improved, run.log);
  EXPECT_EQ(gappy.rejected, 300);
  // The gap's samples give no estimate, and the derivative window fills again after it.
  const std::size_t window = 2 * std::size_t(e.improved.derivative.half_window) + 1;
  EXPECT_LE(gappy.estimates.size() + 300, clean.estimates.size());
  EXPECT_GE(gappy.estimates.size() + 300 + window, clean.estimates.size());
  // After the gap the estimates join the clean run's again.
  const auto tail = [](const EstimateSeries& s) { return s.estimates.back().inertia_kgm2; };
  EXPECT_NEAR(tail(gappy), tail(clean), 0.05 * std::abs(tail(clean)));
}

TEST(Plausibility, TruthFilesScoreAsTheReproduceReport) {
  const auto e = awas();
  const auto run = shortRun(e, 3.0);
  const auto est = runObserver(ObserverKind::Decoupled, e.improved, run.log);
  // The truth as `impedance simulate --truth` writes it.
  std::string csv = "t_s,stiffness_Nm_per_rad,damping_Nms_per_rad,inertia_kgm2\n";
  char row[160];
  for (std::size_t i = 0; i < run.log.size(); ++i) {
    std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g,%.17g\n", run.log[i].t_s, run.stiffness_true_Nm_per_rad[i],
                  run.damping_true_Nms_per_rad, run.inertia_true_kgm2);
    csv += row;
  }
  long scored = 0;
  const ImpedanceErrors a = meanRelativeErrors(est, parseImpedanceTruth(csv, "truth.csv"), kScoreStart_s, &scored);
  const ImpedanceErrors b = meanRelativeErrors(est, run, e.simulation.sample_time_s, kScoreStart_s);
  EXPECT_GT(scored, 1000);
  EXPECT_NEAR(a.stiffness_mre, b.stiffness_mre, 1e-12);
  EXPECT_NEAR(a.damping_mre, b.damping_mre, 1e-12);
  EXPECT_NEAR(a.inertia_mre, b.inertia_mre, 1e-12);
  test::expectInputError([] { parseImpedanceTruth("t_s,stiffness_Nm_per_rad\n0,1\n", "t.csv"); }, "t.csv",
                         "missing column 'damping_Nms_per_rad'");
}

TEST(Simulator, ARunBeyondTheMemoryBudgetIsRefusedUpFront) {
  auto e = awas();
  e.simulation.duration_s = 1e9;
  try {
    checkSimulationSize(e.simulation, "--duration");
    FAIL() << "a 1e9 s run was accepted";
  } catch (const InputError& err) {
    const std::string what = err.what();
    EXPECT_NE(what.find("--duration"), std::string::npos) << what;
    EXPECT_NE(what.find("TiB of memory"), std::string::npos) << what;  // 1e12 samples x 72 B
    EXPECT_NE(what.find("at most 1 GiB"), std::string::npos) << what;
  }
  test::expectInputError([&] { simulate(e.model, e.simulation); }, "duration_s", "memory");
  e.simulation.duration_s = 3600.0;  // an hour at 1 kHz: 275 MB, within the budget
  EXPECT_NO_THROW(checkSimulationSize(e.simulation, "--duration"));
}

TEST(Simulator, AStopRequestEndsTheRunWithTheLogSoFar) {
  const auto e = awas();
  auto c = e.simulation;
  c.duration_s = 600.0;  // ten minutes simulated: far longer than a test may take
  long calls = 0;
  const auto run = simulate(e.model, c, [&](double fraction) {
    if (++calls == 3) requestStop();  // as SIGINT would, mid-run
    EXPECT_GE(fraction, 0.0);
    EXPECT_LT(fraction, 1.0);
  });
  clearStopRequest();
  EXPECT_TRUE(run.stopped);
  EXPECT_EQ(calls, 3);
  EXPECT_LT(run.log.size(), 600001u / 10);
  EXPECT_EQ(run.log.size(), run.stiffness_true_Nm_per_rad.size());
}
