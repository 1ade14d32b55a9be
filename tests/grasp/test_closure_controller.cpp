// The SoftHand closure controller: PID saturation and anti-windup, the closed-form steady
// state of a P loop on the spring-loaded motor, the step response to one encoder count,
// the stall against a rigid load, and no allocation in a step.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_count.hpp"
#include "bioaware/grasp/closure_controller.hpp"
#include "softhand_fixture.hpp"


namespace bioaware::grasp {
namespace {

void run(const SoftHandModel& m, const TendonLoad& load, ClosureLoop& loop, double closure, double seconds) {
  const int steps = static_cast<int>(seconds / m.pid.period_s);
  for (int k = 0; k < steps; ++k) closureStep(m, load, loop, closure);
}

TEST(Pid, SaturatesAndHoldsTheIntegral) {
  PidGains g;
  g.kp_V_per_rad = 1;
  g.ki_V_per_rad_s = 10;
  g.kd_V_s_per_rad = 0;
  g.period_s = 0.01;
  g.u_max_V = 5;
  PidState s;
  double u = 0;
  EXPECT_EQ(pidStep(g, s, 100, 0, u), PidStatus::Saturated);
  EXPECT_EQ(u, 5);
  EXPECT_EQ(s.integral_rad_s, 0);  // held: the error pushes further into the limit
  // In the linear range the output is the PID sum, the integral the rectangle rule.
  PidState t;
  EXPECT_EQ(pidStep(g, t, 0.2, 0.0, u), PidStatus::Ok);
  EXPECT_NEAR(u, 1 * 0.2 + 10 * 0.2 * 0.01, 1e-15);
  EXPECT_NEAR(t.integral_rad_s, 0.002, 1e-15);
  // Saturated high by the integral while the error turns negative: integrate (unwind).
  s.integral_rad_s = 1;
  EXPECT_EQ(pidStep(g, s, -0.5, 0, u), PidStatus::Saturated);
  EXPECT_EQ(u, 5);
  EXPECT_NEAR(s.integral_rad_s, 1 - 0.005, 1e-12);
  // Derivative on the measurement: a measurement step of 0.01 at kd = 0.1 gives −0.1.
  PidGains d;
  d.kd_V_s_per_rad = 0.1;
  d.period_s = 0.01;
  PidState ds;
  pidStep(d, ds, 0, 0, u);
  pidStep(d, ds, 0, 0.01, u);
  EXPECT_NEAR(u, -0.1, 1e-12);
}

TEST(Pid, BadInputIsAStatusNotAThrow) {
  PidGains g;
  g.kp_V_per_rad = 1;
  PidState s;
  double u = 3;
  EXPECT_EQ(pidStep(g, s, NAN, 0, u), PidStatus::BadInput);
  EXPECT_EQ(u, 0);
  EXPECT_FALSE(s.started);
  EXPECT_STREQ(toString(PidStatus::BadInput), "bad_input");
}

// P only on the free hand's spring: ω = 0 ⇒ kt kp (θ* − θ) / R = k_z r² θ / (N² η).
TEST(ClosureController, ProportionalLoopMatchesTheClosedFormSteadyState) {
  SoftHandModel m = test::softHandModel();
  m.pid.ki_V_per_rad_s = 0;
  m.pid.kd_V_s_per_rad = 0;
  const TendonLoad load = TendonLoad::freeHand(m);
  ClosureLoop loop;
  run(m, load, loop, 50, 8.0);
  const GearMotorModel& g = m.motor;
  const double a = g.torque_constant_Nm_per_A * m.pid.kp_V_per_rad / g.resistance_ohm;
  const double k = m.freeTendonStiffness() * m.spool_radius_m * m.spool_radius_m / (g.gear_ratio * g.gear_ratio * g.gear_efficiency);
  const double target = outputAngleFromClosure(m, 50) * g.gear_ratio;
  const double expect = target * a / (a + k);
  EXPECT_GT(target - expect, 100 * countAngle(g));  // the P error is large, so the test can fail
  EXPECT_NEAR(loop.motor.theta_rad, expect, 1.0 * countAngle(g));
  EXPECT_NEAR(loop.motor.omega_rad_per_s, 0, 0.05);  // quantisation jitter only
}

TEST(ClosureController, StepReachesTheCommandedClosureWithinOneCount) {
  const SoftHandModel& m = test::softHandModel();
  const TendonLoad load = TendonLoad::freeHand(m);
  ClosureLoop loop;
  bool saturated = false;
  double peak = 0;
  for (int k = 0; k < 12000; ++k) {
    saturated |= closureStep(m, load, loop, 60) == PidStatus::Saturated;
    peak = std::max(peak, loopClosure(m, loop));
  }
  EXPECT_TRUE(saturated);  // the 12 V limit is hit on the way
  const double target = outputAngleFromClosure(m, 60) * m.motor.gear_ratio;
  EXPECT_LE(std::abs(loop.motor.theta_rad - target), countAngle(m.motor));
  EXPECT_LT(peak, 60.5);  // anti-windup: no large overshoot after the saturated travel
  EXPECT_NEAR(loop.tension_N, load.tension(tendonFromClosure(m, 60)), 0.01);
  // Closing back to 0 % and commands outside 0–100 % clamp.
  run(m, load, loop, -20, 12.0);
  EXPECT_LE(std::abs(loop.motor.theta_rad), countAngle(m.motor));
}

TEST(ClosureController, StallsAgainstARigidLoadAtTheMotorTorque) {
  const SoftHandModel& m = test::softHandModel();
  TendonLoad wall;  // slack for 20 mm, then 10⁸ N/m
  wall.points = 3;
  wall.z_m = {0.0, 0.020, 0.021};
  wall.T_N = {0.0, 0.0, 1e5};
  ClosureLoop loop;
  run(m, wall, loop, 100, 6.0);
  EXPECT_EQ(loop.status, PidStatus::Saturated);
  EXPECT_NEAR(loop.voltage_V, m.motor.supply_V, 1e-12);
  const double stall = m.motor.stallOutputTorque() / m.spool_radius_m;
  EXPECT_NEAR(loop.tension_N, stall, 0.01 * stall);
  // Anti-windup: the integral stopped growing while saturated.
  const double held = loop.pid.integral_rad_s;
  run(m, wall, loop, 100, 1.0);
  EXPECT_EQ(loop.pid.integral_rad_s, held);
}

TEST(ClosureController, StepAllocatesNothing) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  const SoftHandModel& m = test::softHandModel();
  const TendonLoad load = TendonLoad::freeHand(m);
  ClosureLoop loop;
  closureStep(m, load, loop, 30);
  EXPECT_EQ(test::countAllocations([&] {
              for (int k = 0; k < 100; ++k) closureStep(m, load, loop, 30);
            }),
            0);
}

}  // namespace
}  // namespace bioaware::grasp
