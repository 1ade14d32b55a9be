// The qbmove's sinh-spring VSA (models/vsa/qbmove.yaml): the user guide's numbers, the
// stiffness as the derivative of the elastic torque, the motor loads of (3.36), a simulated run
// whose truth is the closed form, and the file's checks.
#include <gtest/gtest.h>

#include <cmath>

#include "bioaware/impedance/evaluation.hpp"
#include "bioaware/impedance/model_text.hpp"
#include "test_util.hpp"

using namespace bioaware::impedance;

namespace {
const std::string kQbmove = std::string(BIOAWARE_SOURCE_DIR) + "/models/vsa/qbmove.yaml";
}  // namespace

TEST(QbmoveModel, TheUserGuidesSprings) {
  const VsaModel m = loadVsaExperiment(kQbmove).model;
  EXPECT_EQ(m.kind, VsaKind::Qbmove);
  EXPECT_STREQ(toString(m.kind), "qbmove");
  // qbmove Advanced user guide, sec. 3.2.2: k1 = 0.0026 N m, a1 = 8.9995 1/rad, k2 = 0.0011 N m,
  // a2 = 8.9989 1/rad; sigma = a1 k1 cosh(a1 (x - q1)) + a2 k2 cosh(a2 (x - q2)).
  EXPECT_NEAR(linkStiffness(m, 0, 0, 0), 0.0026 * 8.9995 + 0.0011 * 8.9989, 1e-15);
  const double d = 0.5;  // co-contraction: theta1 = d, theta2 = -d
  EXPECT_NEAR(linkStiffness(m, 0, d, -d), 0.0026 * 8.9995 * std::cosh(8.9995 * d) + 0.0011 * 8.9989 * std::cosh(8.9989 * d), 1e-12);
  EXPECT_NEAR(elasticTorque(m, 0.1, d, -d), 0.0026 * std::sinh(8.9995 * (0.1 - d)) + 0.0011 * std::sinh(8.9989 * (0.1 + d)), 1e-15);
}

TEST(QbmoveModel, StiffnessIsTheDerivativeOfTheElasticTorque) {
  const VsaModel m = loadVsaExperiment(kQbmove).model;
  for (const auto& [q, th1, th2] : {std::tuple{0.0, 0.0, 0.0}, std::tuple{0.2, 0.5, -0.3}, std::tuple{-0.4, 0.1, -0.7}}) {
    const double h = 1e-6;
    const double fd = (elasticTorque(m, q + h, th1, th2) - elasticTorque(m, q - h, th1, th2)) / (2 * h);
    EXPECT_NEAR(linkStiffness(m, q, th1, th2), fd, 1e-6 * std::abs(fd)) << q << " " << th1 << " " << th2;
  }
}

TEST(QbmoveModel, TheMotorsCarryEachTheirSpring) {
  // (3.36): I q'' = tau_ext - N q' - (K1 + K2); B_i theta_i'' = tau_i - D_i theta_i' + K_i.
  const VsaModel m = loadVsaExperiment(kQbmove).model;
  VsaState x;
  x << 0.1, 0.0, 0.4, 0.0, -0.2, 0.0;
  const VsaState dx = vsaDynamics(m, x, 0.0, 0.0, 0.0);
  const double K1 = m.sinh_k1_Nm * std::sinh(m.sinh_a1_per_rad * (0.1 - 0.4));
  const double K2 = m.sinh_k2_Nm * std::sinh(m.sinh_a2_per_rad * (0.1 + 0.2));
  EXPECT_NEAR(dx[1], -(K1 + K2) / m.I_kg_m2, 1e-12);
  EXPECT_NEAR(dx[3], K1 / m.B1_kg_m2, 1e-12);
  EXPECT_NEAR(dx[5], K2 / m.B2_kg_m2, 1e-12);
}

TEST(QbmoveModel, ASimulatedRunsTruthIsTheClosedForm) {
  VsaExperiment e = loadVsaExperiment(kQbmove);
  e.simulation.duration_s = 2.0;
  e.simulation.encoder_bits = 32;  // the truth is of the true angles: compare without quantization
  const SimulatedRun run = simulate(e.model, e.simulation);
  ASSERT_EQ(run.log.size(), run.stiffness_true_Nm_per_rad.size());
  double lo = 1e9, hi = 0;
  for (std::size_t k = 0; k < run.log.size(); k += 50) {
    const ImpedanceSample& s = run.log[k];
    const double closed = linkStiffness(e.model, s.q_rad, s.theta1_rad, s.theta2_rad);
    EXPECT_NEAR(run.stiffness_true_Nm_per_rad[k], closed, 1e-6 * closed) << k;
    if (s.t_s < 0.5) continue;  // from rest (all angles 0): the co-contraction builds up first
    lo = std::min(lo, closed);
    hi = std::max(hi, closed);
  }
  // The co-contraction torque (0.08 N m +- a sine and sawtooth) stiffens the springs: the
  // stiffness moves, and once contracted stays well above the uncontracted 0.033 N m/rad.
  EXPECT_GT(hi / lo, 1.2);
  EXPECT_GT(lo, 0.1);
}

TEST(QbmoveModel, BadSpringsNameTheField) {
  const std::string base = "name: q\nkind: qbmove\nsinh_k1_Nm: 0.0026\nsinh_a1_per_rad: 9\nsinh_k2_Nm: 0.0011\n";
  bioaware::test::expectInputError([&] { parseVsaModel(base, "m.yaml"); }, "sinh_a2_per_rad", "missing");
  bioaware::test::expectInputError([&] { parseVsaModel(base + "sinh_a2_per_rad: -9\n", "m.yaml"); }, "sinh_a2_per_rad", "-9");
  bioaware::test::expectInputError([&] { parseVsaModel(base + "sinh_a2_per_rad: 900\n", "m.yaml"); }, "sinh_a2_per_rad", "900");
}
