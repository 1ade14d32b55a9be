// `impedance observe`, `simulate` and `search-regime` as typed calls: the sample-time and window
// rules, a config that means what it says, estimates that cannot be named in warnings, the
// stream equal to the batch, the CSV writers against their readers, and the JSON keys.
#include "bioaware/impedance/observe.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "bioaware/core/model_path.hpp"
#include "bioaware/impedance/faulty_sensors.hpp"
#include "bioaware/impedance/json.hpp"
#include "bioaware/impedance/plausibility.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::impedance;

namespace {

std::string model(const char* name) { return findModel(name).string(); }

VsaExperiment experiment(const char* name) { return loadVsaExperiment(model(name)); }

SimulatedRun shortRun(const VsaExperiment& e, double duration_s) {
  SimulationConfig c = e.simulation;
  c.duration_s = duration_s;
  return simulate(e.model, c);
}

ImpedanceTruth truthOf(const SimulatedRun& run) {
  ImpedanceTruth t;
  for (std::size_t i = 0; i < run.log.size(); ++i) {
    t.t_s.push_back(run.log[i].t_s);
    t.stiffness_Nm_per_rad.push_back(run.stiffness_true_Nm_per_rad[i]);
    t.damping_Nms_per_rad.push_back(run.damping_true_Nms_per_rad);
    t.inertia_kgm2.push_back(run.inertia_true_kgm2);
  }
  return t;
}

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  return std::any_of(warnings.begin(), warnings.end(), [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

std::set<std::string> keysOf(const Json& j) {
  std::set<std::string> out;
  for (auto it = j.begin(); it != j.end(); ++it) out.insert(it.key());
  return out;
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bioaware_observe_" + name)).string();
}

}  // namespace

TEST(Observe, TheSampleTimeIsTheMedianStepNotTheMean) {
  std::vector<ImpedanceSample> log(101);
  for (std::size_t i = 0; i < log.size(); ++i) log[i].t_s = 1e-3 * static_cast<double>(i);
  for (std::size_t i = 50; i < log.size(); ++i) log[i].t_s += 0.5;  // a device dropped half a second
  const double mean = (log.back().t_s - log.front().t_s) / 100.0;
  EXPECT_NEAR(mean, 6e-3, 1e-12);
  EXPECT_NEAR(medianSampleTime(log), 1e-3, 1e-15);
  test::expectInputError([] { medianSampleTime(std::vector<ImpedanceSample>(1), "one.csv"); }, "one.csv", "at least 2");
  std::vector<ImpedanceSample> still(5);  // every t_s 0
  test::expectInputError([&] { medianSampleTime(still, "still.csv"); }, "still.csv", "must increase");
}

TEST(Observe, AModelAsConfigTakesItsTunedObserverAndMotor) {
  // The agonist-antagonist's own tuning: Sigma from its torque sensor, B1 and D1 of its motor.
  const ObserverTuning t = loadObserverTuning(model("agonist_antagonist"));
  const VsaExperiment e = experiment("agonist_antagonist");
  ASSERT_TRUE(t.model.has_value());
  EXPECT_EQ(t.model->name, "agonist_antagonist");
  EXPECT_EQ(t.config.spring_torque, SpringTorqueSource::Sensor);
  EXPECT_EQ(t.config.derivative.half_window, e.improved.derivative.half_window);
  EXPECT_EQ(t.config.stiffness.terms.size(), e.improved.stiffness.terms.size());
  EXPECT_EQ(t.config.B1_kg_m2, e.model.B1_kg_m2);
  EXPECT_EQ(t.config.D1_N_m_s_per_rad, e.model.D1_N_m_s_per_rad);
  // A bare map is what it says: the default tuning takes Sigma from the motor equation.
  const ObserverTuning d = loadObserverTuning(model("observer_default"));
  EXPECT_FALSE(d.model.has_value());
  EXPECT_EQ(d.config.spring_torque, SpringTorqueSource::MotorEquation);
  EXPECT_EQ(d.config.B1_kg_m2, 0.0);
  test::expectInputError([] { parseObserverTuning("model: {name: x}\n", "m.yaml"); }, "m.yaml", "missing");
  test::expectInputError([] { parseObserverTuning("derivative: {kind: magic}\n", "o.yaml"); }, "o.yaml: derivative.kind",
                         "magic");
}

TEST(Observe, TheModelsTuningReachesTheReportsErrorOnItsLog) {
  // The tuned observer of agonist_antagonist.yaml on its own experiment: the stiffness error
  // the reproduction reaches with it, equal to meanRelativeErrors over the same run.
  const VsaExperiment e = experiment("agonist_antagonist");
  const SimulatedRun run = shortRun(e, 6.0);
  const ObserverTuning t = loadObserverTuning(model("agonist_antagonist"));
  ObserveRequest r;
  r.log = run.log;
  r.config = t.config;
  r.model = t.model;
  r.truth = truthOf(run);
  const ObserveResult out = observe(r);
  ASSERT_TRUE(out.errors.has_value());
  const ImpedanceErrors report = meanRelativeErrors(out.series, run, e.simulation.sample_time_s, kScoreStart_s);
  EXPECT_NEAR(out.errors->stiffness_mre, report.stiffness_mre, 1e-12);
  EXPECT_NEAR(out.errors->inertia_mre, report.inertia_mre, 1e-12);
  EXPECT_LT(out.errors->stiffness_mre, 0.03);
  EXPECT_TRUE(out.warnings.empty()) << out.warnings.front();
  EXPECT_NEAR(out.sample_time_s, e.simulation.sample_time_s, 1e-12);
  // The default tuning with Sigma from the motor equation, as the CLI ran before its config
  // meant what it says: far worse on this actuator.
  ObserveRequest d = r;
  d.config = loadObserverTuning(model("observer_default")).config;
  d.config.B1_kg_m2 = e.model.B1_kg_m2;
  d.config.D1_N_m_s_per_rad = e.model.D1_N_m_s_per_rad;
  d.model.reset();
  EXPECT_GT(observe(d).errors->stiffness_mre, 10.0 * out.errors->stiffness_mre);
}

TEST(Observe, EstimatesThatCannotBeAreNamed) {
  // The thesis's combined observer on the agonist-antagonist's log without a link torque: its
  // EKF does not converge (docs/impedance.md), its final estimates are no actuator's.
  const VsaExperiment e = experiment("agonist_antagonist");
  const SimulatedRun run = shortRun(e, 6.0);
  ObserveRequest r;
  r.log = run.log;
  r.observer = ObserverKind::Combined;
  r.config = loadObserverTuning(model("observer_default")).config;
  r.config.B1_kg_m2 = e.model.B1_kg_m2;
  r.config.D1_N_m_s_per_rad = e.model.D1_N_m_s_per_rad;
  const ObserveResult bare = observe(r);
  const double K = bare.final.stiffness_Nm_per_rad;
  const auto [lo, hi] = std::minmax_element(run.stiffness_true_Nm_per_rad.begin(), run.stiffness_true_Nm_per_rad.end());
  ASSERT_TRUE(K > kFarFactor * *hi || K < *lo / kFarFactor) << "the combined observer converged: " << K;
  // Without model or truth, the torque sensor's evidence still says so.
  EXPECT_TRUE(mentions(bare.warnings, "torque sensor disagree")) << ::testing::PrintToString(bare.warnings);
  r.model = e.model;
  const ObserveResult judged = observe(r);
  EXPECT_TRUE(mentions(judged.warnings, "stiffness estimate")) << ::testing::PrintToString(judged.warnings);
  EXPECT_TRUE(mentions(judged.warnings, "the model 'agonist_antagonist'"));
  if (judged.final.damping_Nms_per_rad < 0.0) {
    EXPECT_TRUE(mentions(judged.warnings, "damping estimate"));
  }
  if (judged.final.inertia_kgm2 > kFarFactor * e.model.I_kg_m2) {
    EXPECT_TRUE(mentions(judged.warnings, "inertia estimate"));
  }
}

TEST(Observe, TheFinalEstimateAgainstRanges) {
  EstimateRange truth;
  truth.source = "the truth";
  truth.stiffness_Nm_per_rad = {2.0, 5.0};
  truth.damping_Nms_per_rad = {0.0127, 0.0127};
  truth.inertia_kgm2 = {0.0179, 0.0179};
  Plausibility p;
  checkFinalEstimate({1.0, 3563.0, -17.4, 15.8}, {truth}, p);
  ASSERT_EQ(p.warnings.size(), 3u) << ::testing::PrintToString(p.warnings);
  EXPECT_TRUE(mentions(p.warnings, "damping estimate -17.4 N m s/rad is negative"));
  EXPECT_TRUE(mentions(p.warnings, "stiffness estimate 3.56e+03 N m/rad is 713 times above 2–5 N m/rad (the truth)"));
  EXPECT_TRUE(mentions(p.warnings, "inertia estimate 15.8 kg m^2 is 883 times above"));
  Plausibility ok;
  checkFinalEstimate({1.0, 2.0 / 2.9, 0.0127 * 2.9, 0.0179 / 2.9}, {truth}, ok);  // within the factor 3
  EXPECT_TRUE(ok.warnings.empty()) << ok.warnings.front();
  Plausibility none;
  checkFinalEstimate({1.0, 4.0, NAN, NAN}, {truth}, none);  // no estimate yet is no finding
  EXPECT_TRUE(none.warnings.empty());
  // The spring: 100 N m/rad over a 0.2 rad deflection is 20 N m; a sensor that saw 1 N m disagrees.
  Plausibility spring;
  checkSpringEvidence(100.0, 0.2, 1.0, spring);
  EXPECT_TRUE(mentions(spring.warnings, "20 N m of spring torque, 20 times"));
  Plausibility fits;
  checkSpringEvidence(100.0, 0.2, 19.0, fits);
  checkSpringEvidence(100.0, 0.2, 0.0, fits);  // no torque sensor: nothing judged
  EXPECT_TRUE(fits.warnings.empty());
}

TEST(Observe, TheModelsRangeIsItsStiffnessOverTheLoggedAngles) {
  const VsaExperiment e = experiment("awas");
  const SimulatedRun run = shortRun(e, 2.0);
  const EstimateRange r = modelRange(e.model, run.log);
  // The simulator's truth is dSigma/dq at the true angles, the range's at the logged (encoder)
  // ones: equal to the encoders' resolution.
  const auto [lo, hi] = std::minmax_element(run.stiffness_true_Nm_per_rad.begin(), run.stiffness_true_Nm_per_rad.end());
  EXPECT_NEAR(r.stiffness_Nm_per_rad.lo, *lo, 1e-3 * *lo);
  EXPECT_NEAR(r.stiffness_Nm_per_rad.hi, *hi, 1e-3 * *hi);
  EXPECT_EQ(r.inertia_kgm2.lo, e.model.I_kg_m2);
  EXPECT_EQ(r.damping_Nms_per_rad.hi, e.model.N_N_m_s_per_rad);
}

TEST(Observe, AStreamIsJudgedAsTheLog) {
  const VsaExperiment e = experiment("awas");
  const SimulatedRun run = shortRun(e, 3.0);
  ObserveRequest r;
  r.log = run.log;
  r.config = e.improved;
  r.model = e.model;
  const ObserveResult batch = observe(r);
  ImpedanceObserverConfig c = e.improved;
  c.sample_time_s = batch.sample_time_s;
  ImpedanceObservation stream(ObserverKind::Decoupled, c, e.model, "qbmove");
  stream.reserve(run.log.size());
  for (const auto& s : run.log) stream.push(s);
  const ObserveResult live = stream.finish();
  ASSERT_EQ(live.series.estimates.size(), batch.series.estimates.size());
  EXPECT_EQ(live.final.stiffness_Nm_per_rad, batch.final.stiffness_Nm_per_rad);
  EXPECT_EQ(live.final.inertia_kgm2, batch.final.inertia_kgm2);
  EXPECT_EQ(live.warnings, batch.warnings);
  EXPECT_EQ(live.samples, run.log.size());
  // A stream with too few samples for the derivative window has no estimate to give.
  ImpedanceObservation early(ObserverKind::Decoupled, c, std::nullopt, "qbmove");
  early.push(run.log[0]);
  test::expectInputError([&] { early.finish(); }, "qbmove", "no estimate");
}

TEST(Observe, BadRequestsNameTheirField) {
  const VsaExperiment e = experiment("awas");
  const SimulatedRun run = shortRun(e, 1.0);
  ObserveRequest r;
  r.log = run.log;
  r.log_name = "log.csv";
  r.config = loadObserverTuning(model("observer_default")).config;  // Sigma from the motor equation
  test::expectInputError([&] { observe(r); }, "B1_kg_m2", "none");
  r.config.B1_kg_m2 = -1.0;
  test::expectInputError([&] { observe(r); }, "B1_kg_m2", "-1");
  r.config.B1_kg_m2 = e.model.B1_kg_m2;
  r.config.D1_N_m_s_per_rad = NAN;
  test::expectInputError([&] { observe(r); }, "D1_N_m_s_per_rad", "nan");
  r.config.D1_N_m_s_per_rad = e.model.D1_N_m_s_per_rad;
  ObserveRequest short_log = r;
  short_log.log.resize(40);  // the default Savitzky-Golay window holds 41 samples
  test::expectInputError([&] { observe(short_log); }, "log.csv", "at least 41 rows");
  ObserveRequest late = r;
  late.truth = ImpedanceTruth{{100.0, 101.0}, {1, 1}, {1, 1}, {1, 1}};
  test::expectInputError([&] { observe(late); }, "truth", "no estimate falls");
  // A wrong B1 is certainly wrong: refused, not a result (plausibility.hpp).
  ObserveRequest wrong = r;
  wrong.log = shortRun(e, 4.0).log;
  wrong.config.B1_kg_m2 = 20.0 * e.model.B1_kg_m2;
  test::expectInputError([&] { observe(wrong); }, "log.csv", "cannot be right");
}

TEST(Observe, TheCsvWritersRoundTripThroughTheirReaders) {
  const VsaExperiment e = experiment("awas");
  const SimulatedRun run = shortRun(e, 1.0);
  const EstimateSeries series = runObserver(ObserverKind::Decoupled, e.improved, run.log);
  const std::string est = tempPath("est.csv"), truth = tempPath("truth.csv");
  writeImpedanceEstimates(est, series);
  const EstimateSeries back = readImpedanceEstimates(est);
  ASSERT_EQ(back.estimates.size(), series.estimates.size());
  for (std::size_t i = 0; i < back.estimates.size(); ++i) {
    EXPECT_EQ(back.estimates[i].t_s, series.estimates[i].t_s);
    EXPECT_EQ(back.estimates[i].stiffness_Nm_per_rad, series.estimates[i].stiffness_Nm_per_rad);
    if (std::isnan(series.estimates[i].inertia_kgm2)) {
      EXPECT_TRUE(std::isnan(back.estimates[i].inertia_kgm2));  // an empty cell, read as NaN
    } else {
      EXPECT_EQ(back.estimates[i].inertia_kgm2, series.estimates[i].inertia_kgm2);
    }
  }
  writeImpedanceTruth(truth, run);
  const ImpedanceTruth t = readImpedanceTruth(truth);
  ASSERT_EQ(t.t_s.size(), run.log.size());
  EXPECT_EQ(t.stiffness_Nm_per_rad.back(), run.stiffness_true_Nm_per_rad.back());
  EXPECT_EQ(t.inertia_kgm2.front(), run.inertia_true_kgm2);
  // The truth file scores as the run does (17 digits written: the same doubles).
  const ImpedanceErrors a = meanRelativeErrors(series, t, 0.5), b = meanRelativeErrors(series, run, 1e-3, 0.5);
  EXPECT_NEAR(a.stiffness_mre, b.stiffness_mre, 1e-12);
  std::remove(est.c_str());
  std::remove(truth.c_str());
  test::expectInputError([] { parseImpedanceEstimates("t_s,stiffness_Nm_per_rad,damping_Nms_per_rad\n0,1,1\n", "e.csv"); },
                         "e.csv", "inertia_kgm2");
}

TEST(Observe, TheJsonKeysAreTheFieldNames) {
  ObserveResult r;
  r.final = {1.0, 2.0, NAN, 0.5};
  EXPECT_EQ(keysOf(toJson(r)), (std::set<std::string>{"samples", "skipped_samples", "sample_time_s", "final", "warnings"}));
  EXPECT_EQ(keysOf(toJson(r)["final"]), (std::set<std::string>{"stiffness_Nm_per_rad", "damping_Nms_per_rad", "inertia_kgm2"}));
  EXPECT_TRUE(toJson(r)["final"]["damping_Nms_per_rad"].is_null());
  r.errors = ObserveErrors{};
  EXPECT_EQ(keysOf(toJson(r)["errors"]),
            (std::set<std::string>{"stiffness_mre", "damping_mre", "inertia_mre", "start_s", "scored_estimates"}));
  SimulateResult s;
  EXPECT_EQ(keysOf(toJson(s)), (std::set<std::string>{"samples", "model", "stiffness_range_Nm_per_rad", "damping_Nms_per_rad",
                                                       "inertia_kgm2", "motor_inertia_kgm2", "motor_damping_Nms_per_rad",
                                                       "signal"}));
  s.faults = FaultSummary{"plan.yaml", 9, 1};
  EXPECT_EQ(keysOf(toJson(s)["faults"]), (std::set<std::string>{"plan", "delivered", "dropped"}));
}

TEST(SimulateExperiment, OverridesAreCheckedAndTheSummaryIsTheRuns) {
  SimulateRequest r;
  r.experiment = experiment("awas");
  r.experiment_name = "awas.yaml";
  r.duration_s = 0.5;
  r.seed = 3;
  const SimulateResult out = simulateExperiment(r);
  EXPECT_EQ(out.samples, 501u);
  EXPECT_EQ(&out.sensorLog(), &out.run.log);
  const auto [lo, hi] = std::minmax_element(out.run.stiffness_true_Nm_per_rad.begin(), out.run.stiffness_true_Nm_per_rad.end());
  EXPECT_EQ(out.stiffness_range_Nm_per_rad[0], *lo);
  EXPECT_EQ(out.stiffness_range_Nm_per_rad[1], *hi);
  EXPECT_EQ(out.motor_inertia_kgm2, r.experiment.model.B1_kg_m2);
  for (double bad : {0.0, -1.0, double(INFINITY), double(NAN)}) {
    r.duration_s = bad;
    test::expectInputError([&] { simulateExperiment(r); }, "duration_s", "must be > 0");
  }
  r.duration_s = 1e9;
  test::expectInputError([&] { simulateExperiment(r); }, "duration_s", "of memory");
  r.duration_s.reset();
  r.seed = -1;
  test::expectInputError([&] { simulateExperiment(r); }, "seed", "-1");
  r.seed.reset();
  r.experiment.simulation.duration_s = 1e9;
  test::expectInputError([&] { simulateExperiment(r); }, "awas.yaml: experiment.duration_s", "of memory");
  // Behind a plan: what applyFaults delivers, the truth the true run's.
  SimulateRequest f;
  f.experiment = experiment("awas");
  f.duration_s = 1.0;
  f.faults = parseFaultPlan("seed: 1\nfaults: [{kind: drop, start_s: 0.2, duration_s: 0.3, probability: 0.5}]\n", "p.yaml");
  f.faults_name = "p.yaml";
  const SimulateResult faulty = simulateExperiment(f);
  ASSERT_TRUE(faulty.faults.has_value());
  EXPECT_EQ(faulty.faults->delivered, applyFaults(faulty.run.log, *f.faults, 1e-3).samples.size());
  EXPECT_EQ(faulty.faults->delivered + faulty.faults->dropped, faulty.samples);
  EXPECT_EQ(&faulty.sensorLog(), &faulty.delivered);
  f.faults = parseFaultPlan("faults: [{kind: nan, channel: force_N, start_s: 0}]\n", "q.yaml");
  EXPECT_THROW(simulateExperiment(f), InputError);  // a channel the log has not, before the run
}

TEST(SearchRegime, RangesAreCheckedBeforeTheSearch) {
  RegimeSearchRequest r;
  r.model_path = model("awas");
  r.factor = 0.5;
  test::expectInputError([&] { searchRegime(r); }, "factor", "[1, 100]");
  r.factor = 2.5;
  r.threads = 0;
  test::expectInputError([&] { searchRegime(r); }, "threads", "[1, 64]");
}

TEST(ImpedanceNames, EveryStatusEnumHasItsSnakeCaseWord) {
  EXPECT_STREQ(toString(StepStatus::RejectedNonFinite), "rejected_non_finite");
  EXPECT_STREQ(toString(StepStatus::WarmingUp), "warming_up");
  EXPECT_STREQ(toString(EkfStatus::CovarianceRepaired), "covariance_repaired");
  EXPECT_STREQ(toString(ObserverKind::Combined), "combined");
  EXPECT_STREQ(toString(SpringTorqueSource::MotorEquation), "motor_equation");
  EXPECT_STREQ(toString(DerivativeKind::SavitzkyGolay), "savitzky_golay");
  EXPECT_STREQ(toString(StiffnessLaw::RecursiveLeastSquares), "rls");
  EXPECT_STREQ(toString(VsaKind::AgonistAntagonist), "agonist_antagonist");
  for (const char* name : {"d1_rate", "theta2_d1_theta2_rate", "d2sq_d2_rate"}) EXPECT_STREQ(toString(regressorTermFromName(name)), name);
  EXPECT_EQ(parseObserverKind("decoupled", "f"), ObserverKind::Decoupled);
  test::expectInputError([] { parseObserverKind("kalman", "observer"); }, "observer", "'kalman'");
  test::expectInputError([] { parseSpringTorqueSource("magic", "spring_torque"); }, "spring_torque", "'magic'");
  test::expectInputError([] { regressorTermFromName("nonsense", "stiffness.terms[2]"); }, "stiffness.terms[2]", "d1_rate");
}
