// Regimes: reading them, applying them to an experiment's signals and sensors, the observer
// in degrees against the same observer in radians with its tuning converted, and the printed
// discrete model (3.27).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analytic_vsa.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/impedance/regime.hpp"
#include "bioaware/impedance/model_text.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::impedance;

namespace {

VsaExperiment awas() { return loadVsaExperiment(findModel("vsa/awas.yaml").string()); }

}  // namespace

TEST(ImpedanceRegime, BaseRegimeIsTheExperimentBlock) {
  const auto e = awas();
  const ImpedanceRegime r = baseRegime(e, "hard");
  EXPECT_EQ(r.name, "hard");
  EXPECT_EQ(r.sample_time_s, e.simulation.sample_time_s);
  EXPECT_EQ(r.encoder_bits, 14);
  EXPECT_EQ(r.torque_noise_fraction, 0.002);
  EXPECT_EQ(r.motion_scale, 1.0);
  EXPECT_EQ(r.discrete_model, EkfDiscreteModel::Corrected);
  EXPECT_EQ(r.angle_unit, AngleUnit::Radian);
  // The unchanged regime simulates exactly the experiment.
  const SimulationConfig c = simulationIn(e, r);
  for (double t : {0.0, 0.37, 2.9}) {
    EXPECT_DOUBLE_EQ(c.tau1.at(t), e.simulation.tau1.at(t));
    EXPECT_DOUBLE_EQ(c.tau2.at(t), e.simulation.tau2.at(t));
  }
}

TEST(ImpedanceRegime, ScalesTheMotorTorquePartsApart) {
  const auto e = loadVsaExperiment(findModel("vsa/agonist_antagonist.yaml").string());
  ImpedanceRegime r = baseRegime(e, "x");
  r.motion_scale = 3.0;
  r.stiffness_mean_scale = 5.0;
  r.stiffness_variation_scale = 0.5;
  r.frequency_scale = 2.0;
  const SimulationConfig c = simulationIn(e, r);
  for (const auto* pair : {&c.tau1, &c.tau2}) {
    const MotorTorque& in = pair == &c.tau1 ? e.simulation.tau1 : e.simulation.tau2;
    for (double t : {0.1, 0.77, 1.9}) {
      // motion(t) -> 3 motion(2t); stiffness = offset + variation(t) -> 5 offset + 0.5 variation(2t)
      EXPECT_NEAR(pair->motion.at(t), 3.0 * in.motion.at(2.0 * t), 1e-12);
      const double offset = in.stiffness.offset_Nm;
      EXPECT_NEAR(pair->stiffness.at(t), 5.0 * offset + 0.5 * (in.stiffness.at(2.0 * t) - offset), 1e-12);
    }
  }
}

TEST(ImpedanceRegime, IntegrationStepDividesTheSampleTime) {
  const auto e = awas();
  ImpedanceRegime r = baseRegime(e, "x");
  for (double T : {1e-3, 5e-4, 2.5e-4, 1e-4, 5e-5}) {
    r.sample_time_s = T;
    const SimulationConfig c = simulationIn(e, r);
    EXPECT_LE(c.internal_step_s, 1e-4 + 1e-15) << T;
    const double n = T / c.internal_step_s;
    EXPECT_NEAR(n, std::round(n), 1e-9) << T;
  }
}

TEST(ImpedanceRegime, ReadsOverridesAndRejectsBadValues) {
  const auto e = awas();
  const ImpedanceRegime base = baseRegime(e, "hard");
  const auto r = parseRegime("sample_time_s: 2.0e-4\nmotion_scale: 0.1\ndiscrete_model: printed\n"
                                             "angle_unit: deg\nencoder_bits: 20\ntorque_noise_fraction: 0\n"
                                             "tau_ext: {sines: [{amplitude_Nm: 0.5, frequency_Hz: 0.7}]}", "r.yaml", base, "thesis");
  EXPECT_EQ(r.name, "thesis");
  EXPECT_EQ(r.sample_time_s, 2e-4);
  EXPECT_EQ(r.motion_scale, 0.1);
  EXPECT_EQ(r.frequency_scale, 1.0);  // absent: the base's
  EXPECT_EQ(r.discrete_model, EkfDiscreteModel::Printed);
  EXPECT_EQ(r.angle_unit, AngleUnit::Degree);
  EXPECT_EQ(r.encoder_bits, 20);
  EXPECT_EQ(r.torque_noise_fraction, 0.0);
  ASSERT_EQ(r.tau_ext.sines.size(), 1u);
  EXPECT_EQ(r.tau_ext.sines[0].amplitude_Nm, 0.5);
  bioaware::test::expectInputError([&] { parseRegime("encoder_bits: 40", "r.yaml", base, "x"); },
                         "encoder_bits", "40");
  bioaware::test::expectInputError([&] { parseRegime("discrete_model: euler", "r.yaml", base, "x"); },
                         "discrete_model", "euler");
  bioaware::test::expectInputError([&] { parseRegime("angle_unit: grad", "r.yaml", base, "x"); },
                         "angle_unit", "grad");
  bioaware::test::expectInputError([&] { parseRegime("sample_time_s: -1", "r.yaml", base, "x"); },
                         "sample_time_s", "-1");
  bioaware::test::expectInputError([&] { regimeFromFile(findModel("vsa/awas.yaml").string(), "no_such"); }, "regimes",
                         "no_such");
}

TEST(ImpedanceRegime, ObserverInDegreesIsTheRadianObserverWithItsTuningConverted) {
  // A run in degrees with alpha / k, Q, P0 and x0 scaled by S = diag(k, k, k, 1) and R by k^2
  // (k = 180/pi) is the radian run, transformed: the conversion back to SI must give the same.
  const double k = 180.0 / std::numbers::pi;
  const auto run = impedance::test::linearSpringRun([](double t) { return 50.0 + 20.0 * std::sin(t); }, 3.0);
  ImpedanceObserverConfig rad;
  rad.stiffness = {StiffnessLaw::Gradient, 300.0, 10.0};
  rad.ekf.Q = Eigen::Vector4d(1e-8, 1e-5, 1e-4, 1e-4).asDiagonal();
  rad.ekf.R = Eigen::Vector2d(1e-6, 1e-3).asDiagonal();
  rad.ekf.P0 = Eigen::Vector4d(1.0, 1.0, 1e3, 1e3).asDiagonal();
  rad.ekf.x0 = Eigen::Vector4d(0.0, 0.0, 15.0, 4.0);
  ImpedanceObserverConfig deg = rad;
  const Eigen::Matrix4d S = Eigen::Vector4d(k, k, k, 1.0).asDiagonal();
  deg.stiffness.alpha = rad.stiffness.alpha / k;
  deg.stiffness.initial_Nm_per_rad = rad.stiffness.initial_Nm_per_rad / k;
  deg.ekf.Q = S * rad.ekf.Q * S;
  deg.ekf.P0 = S * rad.ekf.P0 * S;
  deg.ekf.R = k * k * rad.ekf.R;
  deg.ekf.x0 = S * rad.ekf.x0;
  const auto a = runObserverIn(ObserverKind::Decoupled, rad, run.log, AngleUnit::Radian);
  const auto b = runObserverIn(ObserverKind::Decoupled, deg, run.log, AngleUnit::Degree);
  ASSERT_EQ(a.estimates.size(), b.estimates.size());
  for (std::size_t i = 0; i < a.estimates.size(); i += 97) {
    EXPECT_NEAR(b.estimates[i].stiffness_Nm_per_rad, a.estimates[i].stiffness_Nm_per_rad,
                1e-6 * std::abs(a.estimates[i].stiffness_Nm_per_rad) + 1e-9) << i;
    EXPECT_NEAR(b.estimates[i].inertia_kgm2, a.estimates[i].inertia_kgm2, 1e-6 * std::abs(a.estimates[i].inertia_kgm2)) << i;
    EXPECT_NEAR(b.estimates[i].damping_Nms_per_rad, a.estimates[i].damping_Nms_per_rad,
                1e-6 * std::abs(a.estimates[i].damping_Nms_per_rad) + 1e-12) << i;
  }
}

TEST(LinkEkf, PrintedModelIsForwardEulerWithTheInputHeld) {
  const Eigen::Vector4d x(0.1, 2.0, 20.0, 6.0);
  const double u = 1.5, T = 1e-3;
  const Eigen::Vector4d n = LinkEkf::transition(x, u, T, EkfDiscreteModel::Printed);
  const double a = 20.0 * 1.5 - 6.0 * 2.0;  // x3 u - x4 x2: (3.27) with the parameters in place
  EXPECT_DOUBLE_EQ(n[0], 0.1 + T * 2.0);
  EXPECT_DOUBLE_EQ(n[1], 2.0 + T * a);
  const Eigen::Matrix4d F = LinkEkf::transitionJacobian(x, u, T, EkfDiscreteModel::Printed);
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector4d e = Eigen::Vector4d::Zero();
    e[j] = 1e-6;
    const Eigen::Vector4d col = (LinkEkf::transition(x + e, u, T, EkfDiscreteModel::Printed) -
                                 LinkEkf::transition(x - e, u, T, EkfDiscreteModel::Printed)) / 2e-6;
    EXPECT_TRUE(bioaware::test::matricesNear(F.col(j), col, 1e-8)) << "column " << j;
  }
  // The filter predicts with u_(k-1) held: a step after a constant input shows it.
  LinkEkfConfig c;
  c.model = EkfDiscreteModel::Printed;
  c.Q.setZero();
  c.P0 = 1e-12 * Eigen::Matrix4d::Identity();  // trust x0: the prediction is all that moves x
  c.R = 1e6 * Eigen::Matrix2d::Identity();
  c.x0 = Eigen::Vector4d(0.0, 0.0, 20.0, 6.0);
  LinkEkf ekf(c, T);
  ekf.step(1.0, 0.0, 0.0);
  ekf.step(5.0, 0.0, 0.0);  // predicted from u = 1 (held), not 3 (averaged) or 5
  EXPECT_NEAR(ekf.state()[1], T * 20.0 * 1.0, 1e-9);
}
