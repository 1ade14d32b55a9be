// The combined observer (3.22)-(3.24): with no torque on the link (the thesis's experiments)
// the common scale of (K, I, N) is unobservable, so started (1 + e) x the truth it stays
// there; a link torque makes it observable and the estimates converge (docs/impedance.md).
#include <gtest/gtest.h>

#include <cmath>

#include "bioaware/core/model_path.hpp"
#include "bioaware/core/yaml.hpp"
#include "bioaware/impedance/combined_conditions.hpp"
#include "bioaware/impedance/model_text.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::impedance;

namespace {

struct Thesis {
  VsaExperiment e;
  ImpedanceRegime regime;
};

Thesis awasThesis() {
  const std::string path = findModel("vsa/awas.yaml").string();
  Thesis t{loadVsaExperiment(path), regimeFromFile(path, "thesis")};
  t.regime.duration_s = 6.0;
  return t;
}

}  // namespace

TEST(CombinedConditions, StartedNearTruthMovesOnlyTheStart) {
  const auto t = awasThesis();
  const auto c = startedNearTruth(t.e.baseline, t.e.model, 0.1);
  EXPECT_NEAR(1.0 / c.ekf.x0[2], 1.1 * t.e.model.I_kg_m2, 1e-12);
  EXPECT_NEAR(c.ekf.x0[3] / c.ekf.x0[2], 1.1 * t.e.model.N_N_m_s_per_rad, 1e-12);
  EXPECT_NEAR(c.stiffness.initial_Nm_per_rad, 1.1 * linkStiffness(t.e.model, 0, 0, 0), 1e-9);
  EXPECT_EQ(c.ekf.Q, t.e.baseline.ekf.Q);
  EXPECT_EQ(c.ekf.P0, t.e.baseline.ekf.P0);
  EXPECT_EQ(c.stiffness.alpha, t.e.baseline.stiffness.alpha);
}

TEST(CombinedConditions, WithoutLinkTorqueTheCommonScaleStaysWithLinkTorqueItConverges) {
  const auto t = awasThesis();
  for (double e : {0.1, 0.3}) {
    // No link torque: every tail error stays at the initial scale error e (ours, whose EKF and
    // stiffness law converge where the data decide: only the scale is left undecided).
    const CombinedCell still = runCombined(t.e, t.regime, {false, e, 0.0, 0.7, AngleUnit::Radian});
    for (double x : {still.improved_tail.stiffness_mre, still.improved_tail.damping_mre, still.improved_tail.inertia_mre}) {
      EXPECT_NEAR(x, e, 0.15 * e) << e;
    }
    EXPECT_FALSE(still.improved_converged);
    // A 0.5 N m sine on the link pins the scale: the errors fall well below e.
    const CombinedCell moved = runCombined(t.e, t.regime, {false, e, 0.5, 0.7, AngleUnit::Radian});
    EXPECT_TRUE(moved.improved_converged) << e;
    for (double x : {moved.improved_tail.stiffness_mre, moved.improved_tail.damping_mre, moved.improved_tail.inertia_mre}) {
      EXPECT_LT(x, 0.2 * e) << e;
    }
  }
  // Started as printed (x0 = 0, K(0) = 0) with no link torque, the loop's trivial point
  // K = 0, Sigma = 0, u = 0 is self-consistent: no estimate is ever made (every error 1). A link
  // torque moves it off that point, but from so far away it does not converge either.
  const CombinedCell printed = runCombined(t.e, t.regime, {true, 0.0, 0.0, 0.7, AngleUnit::Radian});
  EXPECT_EQ(printed.baseline.stiffness_mre, 1.0);
  EXPECT_EQ(printed.improved.stiffness_mre, 1.0);
  const CombinedCell kicked = runCombined(t.e, t.regime, {true, 0.0, 0.5, 0.7, AngleUnit::Radian});
  EXPECT_FALSE(kicked.baseline_converged);
  EXPECT_FALSE(kicked.improved_converged);
}

TEST(CombinedConditions, ConvergedMeansBelowATenthAndThreeQuartersOfTheStartError) {
  const CombinedStart printed{}, far{false, 0.3, 0.0, 0.7, AngleUnit::Radian}, near{false, 0.1, 0.0, 0.7, AngleUnit::Radian};
  EXPECT_TRUE(combinedConverged({0.09, 0.05, 0.01}, far));    // bound min(0.1, 0.225)
  EXPECT_FALSE(combinedConverged({0.11, 0.05, 0.01}, far));
  EXPECT_TRUE(combinedConverged({0.07, 0.01, 0.01}, near));   // bound 0.075
  EXPECT_FALSE(combinedConverged({0.01, 0.08, 0.01}, near));
  EXPECT_FALSE(combinedConverged({0.105, 0.105, 0.105}, near));  // stayed at the start's scale
  EXPECT_TRUE(combinedConverged({0.09, 0.01, 0.01}, printed));
  EXPECT_FALSE(combinedConverged({0.01, 0.01, 0.11}, printed));
}

TEST(CombinedConditions, ReadsTheGridOfTheModelFile) {
  const std::string path = findModel("vsa/awas.yaml").string();
  const auto grid = loadCombinedGrid(path);
  const auto root = yaml::loadFile(path);
  const auto f = root["combined_conditions"];
  EXPECT_EQ(grid.size(), f["start"].size() * f["tau_ext_amplitude_Nm"].size() * f["angle_unit"].size());
  EXPECT_TRUE(grid.front().as_printed);
  test::expectInputError([] { parseCombinedGrid("start: [printed]\ntau_ext_amplitude_Nm: [0]\n"
                                                  "tau_ext_frequency_Hz: 0.7\nangle_unit: [grads]",
                                                  "c.yaml"); },
                         "angle_unit", "grads");
}

namespace {

/// mean |Sigma_u th2'| / mean |Sigma'| over t >= 1 s of a run: the share of the elastic
/// torque's rate that (3.22)-(3.23) leave out (Sigma_u = dSigma/dth2, central differences).
double sigmaUShare(const VsaModel& m, const SimulatedRun& run, double T) {
  double left_out = 0.0, total = 0.0;
  const double h = 1e-6;
  for (std::size_t k = 1; k + 1 < run.log.size(); ++k) {
    const auto &a = run.log[k - 1], &s = run.log[k], &b = run.log[k + 1];
    if (s.t_s < kScoreFrom_s) continue;
    const double sigma_u =
        (elasticTorque(m, s.q_rad, s.theta1_rad, s.theta2_rad + h) - elasticTorque(m, s.q_rad, s.theta1_rad, s.theta2_rad - h)) /
        (2 * h);
    const double dth2 = (b.theta2_rad - a.theta2_rad) / (2 * T);
    const double dsigma = (elasticTorque(m, b.q_rad, b.theta1_rad, b.theta2_rad) -
                           elasticTorque(m, a.q_rad, a.theta1_rad, a.theta2_rad)) / (2 * T);
    left_out += std::abs(sigma_u * dth2);
    total += std::abs(dsigma);
  }
  return left_out / total;
}

}  // namespace

TEST(CombinedConditions, TheAgonistAntagonistBreaksTheSmallSigmaUHypothesis) {
  // Sec. 3.4.2 needs "the influence of the term Sigma_u small". On the AwAS the lever moves
  // slowly; on the agonist-antagonist the light motors follow the link, th2' ~ th1' ~ q', and
  // Sigma_u th2' outweighs Sigma' itself (it nearly cancels K (q' - th1')): the combined loop
  // has no condition to converge in (docs/impedance.md).
  for (const auto& [file, low] : {std::pair{"vsa/awas.yaml", true}, std::pair{"vsa/agonist_antagonist.yaml", false}}) {
    const std::string path = findModel(file).string();
    const auto e = loadVsaExperiment(path);
    ImpedanceRegime r = regimeFromFile(path, "thesis");
    r.duration_s = 4.0;
    const SimulatedRun run = simulate(e.model, simulationIn(e, r));
    const double share = sigmaUShare(e.model, run, r.sample_time_s);
    if (low) {
      EXPECT_LT(share, 0.1) << file;
    } else {
      EXPECT_GT(share, 1.0) << file;  // 15 today: larger than Sigma' itself
    }
  }
}
