// The VSA models and their simulator: closed-form stiffness, sensor models, seeded runs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bioaware/impedance/evaluation.hpp"
#include "bioaware/impedance/model_text.hpp"
#include "test_util.hpp"

using namespace bioaware::impedance;

namespace {
const std::string kModels = std::string(BIOAWARE_SOURCE_DIR) + "/models/vsa/";

SimulationConfig shortRun(SimulationConfig c, double duration) {
  c.duration_s = duration;
  return c;
}
}  // namespace

TEST(VsaModel, StiffnessIsTheDerivativeOfTheElasticTorque) {
  for (const char* file : {"awas.yaml", "agonist_antagonist.yaml"}) {
    const auto m = loadVsaExperiment(kModels + file).model;
    const double q = 0.2, th1 = 0.05, th2 = m.kind == VsaKind::Awas ? 5.0 : -0.3, h = 1e-6;
    const double fd = (elasticTorque(m, q + h, th1, th2) - elasticTorque(m, q - h, th1, th2)) / (2 * h);
    EXPECT_NEAR(linkStiffness(m, q, th1, th2), fd, 1e-6 * std::abs(fd)) << file;
  }
}

TEST(VsaModel, AwasSpansTable32Stiffness) {
  const auto m = loadVsaExperiment(kModels + "awas.yaml").model;
  EXPECT_NEAR(linkStiffness(m, 0, 0, 0), 130.0, 1.0);                      // r = r0
  EXPECT_NEAR(linkStiffness(m, 0, 0, (m.r0_m - 0.0274) / m.n_m_per_rad), 30.0, 0.5);  // (3.34)
}

TEST(VsaModel, BadYamlNamesTheField) {
  bioaware::test::expectInputError(
      [] { parseVsaModel("name: x\nkind: sarrus\n", "m.yaml"); }, "kind", "sarrus");
  bioaware::test::expectInputError(
      [] {
        parseVsaModel("name: x\nkind: agonist_antagonist\ncubic_spring_Nm_per_rad3: -1\n", "m.yaml");
      },
      "cubic_spring_Nm_per_rad3", "-1");
}

TEST(Simulator, SameSeedSameLogOtherSeedOtherNoise) {
  const auto e = loadVsaExperiment(kModels + "awas.yaml");
  const auto c = shortRun(e.simulation, 0.5);
  const auto a = simulate(e.model, c), b = simulate(e.model, c);
  auto c2 = c;
  c2.seed += 1;
  const auto d = simulate(e.model, c2);
  ASSERT_EQ(a.log.size(), 501u);
  bool differs = false;
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    EXPECT_EQ(a.log[i].tau_spring_Nm, b.log[i].tau_spring_Nm);
    EXPECT_EQ(a.log[i].q_rad, b.log[i].q_rad);
    differs |= a.log[i].tau_spring_Nm != d.log[i].tau_spring_Nm;
    EXPECT_EQ(a.log[i].q_rad, d.log[i].q_rad);  // the seed moves only the noise
  }
  EXPECT_TRUE(differs);
  // Observers are deterministic too.
  const auto ea = runObserver(ObserverKind::Decoupled, e.improved, a.log);
  const auto eb = runObserver(ObserverKind::Decoupled, e.improved, b.log);
  EXPECT_EQ(ea.estimates.back().stiffness_Nm_per_rad, eb.estimates.back().stiffness_Nm_per_rad);
}

TEST(Simulator, SensorModels) {
  const auto e = loadVsaExperiment(kModels + "awas.yaml");
  auto c = shortRun(e.simulation, 2.0);
  const auto run = simulate(e.model, c);
  const double res = 2 * std::numbers::pi / 16384.0;
  double sum2 = 0.0;
  for (std::size_t i = 0; i < run.log.size(); ++i) {
    const auto& s = run.log[i];
    for (double a : {s.q_rad, s.theta1_rad, s.theta2_rad}) EXPECT_NEAR(a / res, std::round(a / res), 1e-6);
    sum2 += s.tau_ext_Nm * s.tau_ext_Nm;  // tau_ext = 0: pure sensor noise
    EXPECT_NEAR(s.t_s, i * 1e-3, 1e-12);
  }
  const double sigma = std::sqrt(sum2 / run.log.size());
  EXPECT_NEAR(sigma, 0.002 * 80.0, 0.1 * 0.002 * 80.0);
}

TEST(Simulator, RejectsBadConfig) {
  const auto e = loadVsaExperiment(kModels + "awas.yaml");
  auto c = e.simulation;
  c.internal_step_s = 2e-4;
  bioaware::test::expectInputError([&] { simulate(e.model, c); }, "internal_step_s", "0.0002");
  c = e.simulation;
  c.sample_time_s = 1.05e-3;
  bioaware::test::expectInputError([&] { simulate(e.model, c); }, "sample_time_s", "multiple");
}

TEST(Simulator, AgonistAntagonistStiffnessVaries) {
  const auto e = loadVsaExperiment(kModels + "agonist_antagonist.yaml");
  const auto run = simulate(e.model, e.simulation);
  double lo = 1e9, hi = 0.0;
  for (std::size_t i = 1000; i < run.log.size(); ++i) {
    lo = std::min(lo, run.stiffness_true_Nm_per_rad[i]);
    hi = std::max(hi, run.stiffness_true_Nm_per_rad[i]);
  }
  EXPECT_GT(hi, 1.5 * lo);
}
