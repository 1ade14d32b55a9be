// The controller factory: each family and mode gets its controller with the model's law and
// nothing else (a model edit is the only way to change a gain), the rate divider follows the
// declared rate, and the in-place slot builds and steps without touching the heap.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "alloc_count.hpp"
#include "bioaware/runtime/fyd2_controllers.hpp"
#include "test_util.hpp"

namespace bioaware::runtime {
namespace {

using namespace bioaware::softness;
constexpr double kDeg = std::numbers::pi / 180.0;

Fyd2Reading untouched() {
  Fyd2Reading r;
  r.t_s = 0.01, r.stretch_measured_rad = 30 * kDeg, r.force_fresh = true, r.force_N = 0.0;
  return r;
}

TEST(Fyd2Controllers, EachFamilyAndModeGetsItsController) {
  const Fyd2Model m = defaultFyd2Model();
  EXPECT_NE(dynamic_cast<ThesisStiffnessController*>(
                makeFyd2Controller(m, Fyd2ControllerFamily::Thesis, ControlMode::Stiffness, 1000.0, 0.01).get()), nullptr);
  EXPECT_NE(dynamic_cast<ThesisFaController*>(
                makeFyd2Controller(m, Fyd2ControllerFamily::Thesis, ControlMode::Fa, 7e7, 0.01).get()), nullptr);
  EXPECT_NE(dynamic_cast<ImprovedStiffnessController*>(
                makeFyd2Controller(m, Fyd2ControllerFamily::Improved, ControlMode::Stiffness, 1000.0, 1e-3).get()), nullptr);
  EXPECT_NE(dynamic_cast<ImprovedFaController*>(
                makeFyd2Controller(m, Fyd2ControllerFamily::Improved, ControlMode::Fa, 7e7, 1e-3).get()), nullptr);
  test::expectInputError([&] { makeFyd2Controller(m, Fyd2ControllerFamily::Thesis, ControlMode::Manual, 1.0, 0.01); },
                         "mode", "manual");
  test::expectInputError([&] { makeFyd2Controller(m, Fyd2ControllerFamily::Thesis, ControlMode::Stiffness, -1.0, 0.01); },
                         "reference", "-1");
}

TEST(Fyd2Controllers, GainsComeFromTheModelOnly) {
  // The thesis's stiffness PI from 30 deg with no contact (e = 1 N/mm): one incremental step is
  // P + I degrees with the file's P = 1, I = 0.01; doubling P in the model doubles that part.
  Fyd2Model m = defaultFyd2Model();
  const auto first = [&](const Fyd2Model& model) {
    auto c = makeFyd2Controller(model, Fyd2ControllerFamily::Thesis, ControlMode::Stiffness, 1000.0, 0.01);
    return c->step(untouched()) / kDeg - 30.0;
  };
  EXPECT_NEAR(first(m), 1.0 + 0.01, 1e-9);
  m.thesis_stiffness.P = 2.0;
  EXPECT_NEAR(first(m), 2.0 + 0.01, 1e-9);
  // The improved stiffness feed-forward predicts lead_s ahead: with the rate of a press it
  // asks for less stretch (a deeper finger) the longer the lead.
  const auto improved = [&](double lead) {
    Fyd2Model mm = defaultFyd2Model();
    mm.improved.lead_s = lead;
    auto c = makeFyd2Controller(mm, Fyd2ControllerFamily::Improved, ControlMode::Stiffness, 1000.0, 1e-3);
    Fyd2Reading r = untouched();
    double cmd = 0.0;
    for (int k = 0; k < 100; ++k) {
      const double d = 3e-3 + 0.03 * k * 1e-3;  // 30 mm/s
      r.t_s = k * 1e-3, r.force_N = mm.lambda.at(r.stretch_measured_rad) * d * d;
      cmd = c->step(r);
    }
    return cmd;
  };
  EXPECT_LT(improved(0.05), improved(0.0));
}

TEST(Fyd2Controllers, TheRateDividerFollowsTheDeclaredRate) {
  Fyd2Model m = defaultFyd2Model();
  EXPECT_EQ(controllerTicks(m, Fyd2ControllerFamily::Thesis, ControlMode::Stiffness, 1e-3), 10);   // 100 Hz on 1 kHz
  EXPECT_EQ(controllerTicks(m, Fyd2ControllerFamily::Improved, ControlMode::Fa, 1e-3), 1);         // 1 kHz
  EXPECT_EQ(controllerTicks(m, Fyd2ControllerFamily::Improved, ControlMode::Stiffness, 1e-2), 1);  // never below the plant's rate
  m.thesis_fa.rate_hz = 50.0;
  EXPECT_EQ(controllerTicks(m, Fyd2ControllerFamily::Thesis, ControlMode::Fa, 1e-3), 20);
  EXPECT_EQ(describeController(m, Fyd2ControllerFamily::Improved, 1e-2), "improved (100 Hz)");
  EXPECT_EQ(describeController(m, Fyd2ControllerFamily::Thesis, 1e-3), "thesis PI (100 Hz)");
}

TEST(Fyd2Controllers, TheSlotMatchesTheFactoryAndDoesNotAllocate) {
  const Fyd2Model m = defaultFyd2Model();
  Fyd2ControllerSlot slot(m);
  EXPECT_TRUE(slot.empty());
  EXPECT_TRUE(std::isnan(slot.step(untouched())));
  slot.configure(Fyd2ControllerFamily::Thesis, ControlMode::Stiffness, 1000.0, 0.01);
  auto made = makeFyd2Controller(m, Fyd2ControllerFamily::Thesis, ControlMode::Stiffness, 1000.0, 0.01);
  for (int k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(slot.step(untouched()), made->step(untouched()));
  slot.configure(Fyd2ControllerFamily::Thesis, ControlMode::Manual, 0.5, 0.01);
  EXPECT_TRUE(slot.empty());
}

TEST(Fyd2Controllers, ConfiguringTheSlotAllocatesNothing) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  const Fyd2Model m = defaultFyd2Model();
  Fyd2ControllerSlot slot(m);
  double sink = 0.0;
  const long n = bioaware::test::countAllocations([&] {
    for (auto family : {Fyd2ControllerFamily::Thesis, Fyd2ControllerFamily::Improved}) {
      for (auto mode : {ControlMode::Stiffness, ControlMode::Fa, ControlMode::Manual}) {
        slot.configure(family, mode, mode == ControlMode::Fa ? 7e7 : 1000.0, 1e-3);
        sink += slot.empty() ? 0.0 : slot.step(untouched());
      }
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace bioaware::runtime
