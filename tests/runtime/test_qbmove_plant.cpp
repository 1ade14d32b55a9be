// The simulated qbmove behind the firmware: at rest under a preset, the currents carry the
// springs' torques of the closed form k sinh(a (q - theta)); a load on the shaft is carried by
// the two motors together; unpowered motors neither move nor draw current; the preset's rule.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "bioaware/core/model_path.hpp"
#include "bioaware/runtime/qbmove_plant.hpp"
#include "file_text.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::runtime;

namespace {

QbmoveDeviceModel qbmoveModel() { return loadQbmoveDeviceModel(findModel("qbmove").string()); }

/// `seconds` of the plant with both motors on towards `ref`.
void runQbmove(QbmovePlant& p, const std::array<std::int32_t, 2>& ref, double seconds, std::uint8_t activation = 3) {
  const long n = std::lround(seconds / p.step_s());
  for (long k = 0; k < n; ++k) p.step(activation, ref);
}

double qbmoveRad(double ticks) { return ticks * 2.0 * std::numbers::pi / 65536.0; }

}  // namespace

TEST(QbmovePlant, AtRestTheCurrentsCarryTheSpringsOfTheClosedForm) {
  const QbmoveDeviceModel m = qbmoveModel();
  QbmovePlant p(m);
  std::array<std::int32_t, 2> ref{};
  ASSERT_TRUE(p.positionAndStiffness(1000, 32767, ref));
  runQbmove(p, ref, 8.0);  // the link rings down (damping ratio ~0.25 at ~1.5 Hz) to rest
  const auto& x = p.state();
  const double q = x[0], th1 = x[2], th2 = x[4];
  // (3.36) at rest: each motor's torque holds its spring, tau_i = -k_i sinh(a_i (q - theta_i)).
  const double K1 = m.vsa.sinh_k1_Nm * std::sinh(m.vsa.sinh_a1_per_rad * (q - th1));
  const double K2 = m.vsa.sinh_k2_Nm * std::sinh(m.vsa.sinh_a2_per_rad * (q - th2));
  const auto mA = p.currents_mA();
  EXPECT_NEAR(mA[0] * 1e-3 * m.torque_constant_Nm_per_A, -K1, 1e-3);  // a milliampere of quantization
  EXPECT_NEAR(mA[1] * 1e-3 * m.torque_constant_Nm_per_A, -K2, 1e-3);
  EXPECT_NEAR(K1 + K2, 0.0, 1e-5);  // a free shaft: the springs balance
  EXPECT_GT(std::abs(K1), 0.02);    // and they are loaded: the co-contraction
  // The motors are where the servo holds them against that load: ref - tau / kp.
  EXPECT_NEAR(th1, qbmoveRad(ref[0]) - (-K1) / m.servo_kp_Nm_per_rad, 1e-5);
  EXPECT_NEAR(th2, qbmoveRad(ref[1]) - (-K2) / m.servo_kp_Nm_per_rad, 1e-5);
  // The measurements are those angles in ticks of 2^16 a turn.
  std::int16_t t[3];
  p.measurements(t);
  EXPECT_NEAR(qbmoveRad(t[0]), th1, 1e-4);
  EXPECT_NEAR(qbmoveRad(t[2]), q, 1e-4);
  // The truth is the closed-form stiffness at the state.
  EXPECT_NEAR(p.stiffness_Nm_per_rad(), m.vsa.sinh_a1_per_rad * m.vsa.sinh_k1_Nm * std::cosh(m.vsa.sinh_a1_per_rad * (q - th1)) +
                                            m.vsa.sinh_a2_per_rad * m.vsa.sinh_k2_Nm * std::cosh(m.vsa.sinh_a2_per_rad * (q - th2)),
              1e-12);
  EXPECT_EQ(p.damping_Nms_per_rad(), m.vsa.N_N_m_s_per_rad);
  EXPECT_EQ(p.inertia_kgm2(), m.vsa.I_kg_m2);
}

TEST(QbmovePlant, ALoadOnTheShaftIsCarriedByBothMotors) {
  const QbmoveDeviceModel m = qbmoveModel();
  QbmovePlant p(m);
  std::array<std::int32_t, 2> ref{};
  p.positionAndStiffness(0, 16000, ref);
  for (double tau : {0.0, 0.05, -0.1}) {
    p.setExternalTorque(tau);
    runQbmove(p, ref, 8.0);
    const auto mA = p.currents_mA();
    // At rest Sigma = tau_ext and tau_1 + tau_2 = -(K1 + K2) = -tau_ext.
    EXPECT_NEAR((mA[0] + mA[1]) * 1e-3 * m.torque_constant_Nm_per_A, -tau, 2e-3) << tau;
    const auto& x = p.state();
    EXPECT_NEAR(impedance::elasticTorque(m.vsa, x[0], x[2], x[4]), tau, 1e-5) << tau;
  }
}

TEST(QbmovePlant, UnpoweredMotorsNeitherMoveNorDrawCurrent) {
  QbmovePlant p(qbmoveModel());
  runQbmove(p, {20000, -20000}, 1.0, 0);
  EXPECT_EQ(p.currents_mA(), (std::array<std::int16_t, 2>{0, 0}));
  EXPECT_EQ(p.motorTicks(), (std::array<std::int32_t, 2>{0, 0}));
  runQbmove(p, {20000, -20000}, 0.5, 1);  // motor 1 only
  EXPECT_GT(p.motorTicks()[0], 1000);
  EXPECT_EQ(p.currents_mA()[1], 0);
}

TEST(QbmovePlant, ThePresetsRuleIsTheFirmwares) {
  const QbmoveDeviceModel m = qbmoveModel();
  QbmovePlant p(m);
  const double max_ticks = m.max_stiffness_rad * 65536.0 / (2.0 * std::numbers::pi);
  std::array<std::int32_t, 2> r{};
  ASSERT_TRUE(p.positionAndStiffness(500, 32767, r));
  EXPECT_NEAR(r[0], 500 + max_ticks * 32767.0 / 32768.0, 1.0);
  EXPECT_NEAR(r[1], 500 - max_ticks * 32767.0 / 32768.0, 1.0);
  ASSERT_TRUE(p.positionAndStiffness(-1000, -16384, r));  // a negative stiffness swaps the motors
  EXPECT_NEAR(r[0] - r[1], -max_ticks, 1.0);
  // The equilibrium is held within the limits less the co-contraction.
  const double lim = m.position_limit_rad * 65536.0 / (2.0 * std::numbers::pi);
  ASSERT_TRUE(p.positionAndStiffness(32767, 0, r));
  EXPECT_NEAR(r[0], lim - max_ticks, 1.0);
}

TEST(QbmovePlant, TheModelFileIsChecked) {
  // models/vsa/qbmove.yaml with cubic springs in place of its sinh springs: no qbmove.
  std::string text = test::fileText(findModel("qbmove").string());
  std::string cubic;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.find("sinh_") != std::string::npos) continue;
    if (line.find("kind: qbmove") != std::string::npos) line = "  kind: agonist_antagonist\n  cubic_spring_Nm_per_rad3: 10.0";
    cubic += line + "\n";
  }
  test::expectInputError([&] { parseQbmoveDeviceModel(cubic, "q.yaml"); }, "model.kind", "qbmove");
  // A device block without its servo.
  std::string no_servo;
  std::istringstream in2(text);
  for (std::string line; std::getline(in2, line);)
    if (line.find("servo_kp_Nm_per_rad") == std::string::npos) no_servo += line + "\n";
  test::expectInputError([&] { parseQbmoveDeviceModel(no_servo, "q.yaml"); }, "device.servo_kp_Nm_per_rad", "missing");
}
