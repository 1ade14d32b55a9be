// The decoupled and combined observers on analytic linear-spring VSAs, and their configs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analytic_vsa.hpp"
#include "bioaware/impedance/evaluation.hpp"
#include "bioaware/impedance/model_text.hpp"
#include "test_util.hpp"

using namespace bioaware::impedance;

namespace {

ImpedanceObserverConfig improvedConfig() {
  ImpedanceObserverConfig c;
  c.derivative = {DerivativeKind::SavitzkyGolay, 10, 3};
  c.ekf.Q = Eigen::Vector4d(1e-10, 1e-6, 1e-6, 1e-6).asDiagonal();
  c.ekf.R = Eigen::Vector2d(1e-8, 1e-4).asDiagonal();
  c.ekf.P0 = Eigen::Vector4d(1.0, 1.0, 1e4, 1e4).asDiagonal();
  c.stiffness.law = StiffnessLaw::RecursiveLeastSquares;
  c.stiffness.forgetting = 0.98;
  return c;
}

void expectConverged(const EstimateSeries& s, const test::AnalyticRun& r, double tol_K, double tol_IN) {
  ASSERT_FALSE(s.estimates.empty());
  const auto& e = s.estimates.back();
  const long k = std::lround(e.t_s / 1e-3);
  EXPECT_NEAR(e.stiffness_Nm_per_rad, r.stiffness[k], tol_K * r.stiffness[k]);
  EXPECT_NEAR(e.inertia_kgm2, r.I, tol_IN * r.I);
  EXPECT_NEAR(e.damping_Nms_per_rad, r.N, tol_IN * r.N);
}

}  // namespace

TEST(DecoupledObserver, ConvergesOnConstantThenStepStiffness) {
  const auto constant = test::linearSpringRun([](double) { return 60.0; }, 6.0);
  expectConverged(runObserver(ObserverKind::Decoupled, improvedConfig(), constant.log), constant, 0.01, 0.03);
  const auto step = test::linearSpringRun([](double t) { return t < 3.0 ? 40.0 : 100.0; }, 6.0);
  expectConverged(runObserver(ObserverKind::Decoupled, improvedConfig(), step.log), step, 0.01, 0.03);
}

TEST(DecoupledObserver, MotorEquationSourceNeedsOnlyB1AndD1) {
  auto c = improvedConfig();
  c.spring_torque = SpringTorqueSource::MotorEquation;
  c.B1_kg_m2 = 0.1;
  c.D1_N_m_s_per_rad = 1.0;
  const auto run = test::linearSpringRun([](double t) { return t < 3.0 ? 40.0 : 100.0; }, 6.0, 0.05, 0.3, c.B1_kg_m2, c.D1_N_m_s_per_rad);
  expectConverged(runObserver(ObserverKind::Decoupled, c, run.log), run, 0.02, 0.03);
}

TEST(DecoupledObserver, BaselineConvergesWithoutNoise) {
  ImpedanceObserverConfig c;  // backward differences (3.30), gradient law (3.28)
  c.stiffness = {StiffnessLaw::Gradient, 300.0, 0.0};
  c.ekf.Q = Eigen::Vector4d(1e-10, 1e-6, 1e-6, 1e-6).asDiagonal();
  c.ekf.R = Eigen::Vector2d(1e-8, 1e-4).asDiagonal();
  c.ekf.P0 = Eigen::Vector4d(1.0, 1.0, 1e4, 1e4).asDiagonal();
  const auto run = test::linearSpringRun([](double t) { return t < 3.0 ? 40.0 : 100.0; }, 6.0);
  expectConverged(runObserver(ObserverKind::Decoupled, c, run.log), run, 0.02, 0.05);
}

TEST(CombinedObserver, TracksConstantStiffnessAndLosesAStepWhereDecouplingDoesNot) {
  // The combined observer sees only q, th1 and tau_ext; as sec. 3.4.2 says, it needs small
  // initial errors on I, N and K: started at the truth it must stay near it on a constant spring.
  auto c = improvedConfig();
  c.derivative = {DerivativeKind::SavitzkyGolay, 15, 5};  // the third derivative of q enters (3.22)
  c.ekf.x0 = Eigen::Vector4d(0.0, 0.0, 1.0 / 0.05, 0.3 / 0.05);
  c.ekf.P0 = Eigen::Vector4d(1e-6, 1e-6, 1e-2, 1e-2).asDiagonal();
  c.stiffness.initial_Nm_per_rad = 60.0;
  const auto tau_ext = [](double t) { return 1.5 * std::sin(2 * M_PI * 0.7 * t); };
  const auto constant = test::linearSpringRun([](double) { return 60.0; }, 8.0, 0.05, 0.3, 0.1, 1.0, tau_ext);
  // It drifts slowly along the common scale of (K, I, N), which tau_ext alone pins only weakly
  // (about 0.7 %/s here): within 6 % after 8 s.
  expectConverged(runObserver(ObserverKind::Combined, c, constant.log), constant, 0.06, 0.06);
  // A stiffness step at non-zero deflection makes Sigma jump by dK (q - th1), which (3.24)
  // cannot integrate: the rebuilt Sigma keeps an offset and the loop of fig. 3.3 carries it
  // into I, N and K. The decoupled observer measures Sigma and is not affected.
  const auto step = test::linearSpringRun([](double t) { return t < 4.0 ? 60.0 : 100.0; }, 8.0, 0.05, 0.3, 0.1, 1.0, tau_ext);
  const auto combined = runObserver(ObserverKind::Combined, c, step.log).estimates.back();
  const auto decoupled = runObserver(ObserverKind::Decoupled, c, step.log).estimates.back();
  EXPECT_NEAR(decoupled.stiffness_Nm_per_rad, 100.0, 1.0);
  EXPECT_GT(std::abs(combined.stiffness_Nm_per_rad - 100.0), 5.0 * std::abs(decoupled.stiffness_Nm_per_rad - 100.0));
}

TEST(ImpedanceObserver, NaNSampleLeavesStateUnchangedAndIsCounted) {
  const auto run = test::linearSpringRun([](double) { return 60.0; }, 1.0);
  ImpedanceObserver obs(ObserverKind::Decoupled, improvedConfig());
  for (const auto& s : run.log) obs.step(s);
  const auto before = obs.estimate();
  auto bad = run.log.back();
  bad.t_s += 1e-3;
  bad.tau_spring_Nm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(obs.step(bad), StepStatus::RejectedNonFinite);
  bad.tau_spring_Nm = 0.0;
  bad.q_rad = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(obs.step(bad), StepStatus::RejectedNonFinite);
  EXPECT_EQ(obs.rejectedSamples(), 2);
  const auto after = obs.estimate();
  EXPECT_EQ(after.t_s, before.t_s);
  EXPECT_EQ(after.stiffness_Nm_per_rad, before.stiffness_Nm_per_rad);
  EXPECT_EQ(after.inertia_kgm2, before.inertia_kgm2);
}

TEST(ImpedanceObserver, ReportsTheTimeItsEstimateDescribes) {
  ImpedanceObserver obs(ObserverKind::Decoupled, improvedConfig());
  EXPECT_EQ(obs.lag(), 10);
  const auto run = test::linearSpringRun([](double) { return 60.0; }, 0.1);
  int warm = 0;
  for (const auto& s : run.log) warm += obs.step(s) == StepStatus::WarmingUp;
  EXPECT_EQ(warm, 20);
  EXPECT_NEAR(obs.estimate().t_s, run.log.back().t_s - 10e-3, 1e-12);
}

TEST(ImpedanceObserver, ConfigErrorsNameTheField) {
  const std::string good = R"(
derivative: {kind: savitzky_golay, half_window: 10, degree: 3}
ekf: {Q_diag: [1, 1, 1, 1], R_diag: [1, 1], x0: [0, 0, 0, 0], P0_diag: [1, 1, 1, 1]}
stiffness: {law: rls, forgetting: 0.99, p0: 100, terms: [d1_rate], initial_Nm_per_rad: 0}
spring_torque: sensor
)";
  EXPECT_NO_THROW(parseObserverConfig(good, "cfg", 1e-3));
  auto bad = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  bioaware::test::expectInputError([&] { parseObserverConfig(bad("law: rls", "law: magic"), "cfg", 1e-3); },
                                   "stiffness.law", "magic");
  bioaware::test::expectInputError([&] { parseObserverConfig(bad("forgetting: 0.99", "forgetting: 1.5"), "cfg", 1e-3); },
                                   "forgetting", "1.5");
  bioaware::test::expectInputError([&] { parseObserverConfig(bad("R_diag: [1, 1]", "R_diag: [1, 0]"), "cfg", 1e-3); },
                                   "R_diag", "> 0");
  bioaware::test::expectInputError([&] { parseObserverConfig(bad("spring_torque: sensor", "spring_torque: x"), "cfg", 1e-3); },
                                   "spring_torque", "'x'");
}

TEST(ImpedanceObserver, UnknownRegressorTermIsNamed) {
  const std::string text = R"(
derivative: {kind: backward_difference}
ekf: {Q_diag: [1, 1, 1, 1], R_diag: [1, 1], x0: [0, 0, 0, 0], P0_diag: [1, 1, 1, 1]}
stiffness: {law: rls, forgetting: 0.99, p0: 100, terms: [d1_rate, d7_rate], initial_Nm_per_rad: 0}
spring_torque: sensor
)";
  bioaware::test::expectInputError([&] { parseObserverConfig(text, "cfg", 1e-3); },
                                   "terms[1]", "d7_rate");
}
