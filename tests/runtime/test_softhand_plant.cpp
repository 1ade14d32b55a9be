// The simulated qb SoftHand behind the firmware: its closure follows the reference in the
// SoftHand's ticks; at rest the motor's current is the free hand's tendon load of (2.19)
// through the spool, the gearbox and the torque constant; unpowered, nothing is driven.
#include <gtest/gtest.h>

#include <cmath>

#include "bioaware/core/model_path.hpp"
#include "bioaware/runtime/softhand_plant.hpp"

using namespace bioaware;
using namespace bioaware::runtime;

namespace {

grasp::SoftHandModel softHandModel() { return grasp::loadSoftHand(findModel("pisa_iit_softhand").string()); }

void runSoftHand(SoftHandPlant& p, std::int32_t ticks, double seconds, std::uint8_t activation = 1) {
  const long n = std::lround(seconds / p.step_s());
  for (long k = 0; k < n; ++k) p.step(activation, {ticks, 0});
}

}  // namespace

TEST(SoftHandPlant, TheClosureFollowsTheReferenceAndTheCurrentIsTheTendonsLoad) {
  const grasp::SoftHandModel m = softHandModel();
  SoftHandPlant p(m);
  const grasp::TendonLoad load = grasp::TendonLoad::freeHand(m);
  double last_current = 0.0;
  for (double percent : {20.0, 50.0, 80.0}) {
    runSoftHand(p, std::int32_t(std::lround(percent / 100.0 * kSoftHandClosedTicks)), 4.0);
    EXPECT_NEAR(p.closure_percent(), percent, 0.5) << percent;
    std::int16_t t[3];
    p.measurements(t);
    EXPECT_NEAR(t[0], percent / 100.0 * kSoftHandClosedTicks, 0.005 * kSoftHandClosedTicks);
    EXPECT_EQ(t[1], 0);
    // At rest the motor holds the tendon: i = T(z) r_spool / (k_t N eta), z the tendon travel.
    const double z = grasp::tendonFromClosure(m, p.closure_percent());
    const double expected = load.tension(z) * m.spool_radius_m /
                            (m.motor.torque_constant_Nm_per_A * m.motor.gear_ratio * m.motor.gear_efficiency);
    EXPECT_NEAR(p.current_A(), expected, 0.05 * expected + 1e-4) << percent;
    EXPECT_NEAR(p.currents_mA()[0], p.current_A() * 1e3, 0.5);
    EXPECT_GT(p.current_A(), last_current);  // the more closed, the more the bands pull
    last_current = p.current_A();
  }
}

TEST(SoftHandPlant, UnpoweredItIsNotDriven) {
  SoftHandPlant p(softHandModel());
  runSoftHand(p, 19000, 1.0, 0);
  EXPECT_NEAR(p.closure_percent(), 0.0, 1e-9);
  EXPECT_EQ(p.currents_mA()[0], 0);
  std::array<std::int32_t, 2> r{};
  EXPECT_FALSE(p.positionAndStiffness(0, 0, r));  // the SoftHand has no such command
  EXPECT_STREQ(p.kind(), "softhand");
}
