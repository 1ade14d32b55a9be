// FYD-2 tracking sessions: the improved controllers reach the issue's figures, the thesis's PI
// does worse, and a session is nothing but the finger-press profile and the device's tick
// (the same numbers as ticking the device by hand, as the fault matrix and Python do).
#include <gtest/gtest.h>

#include <cmath>

#include "bioaware/core/stop.hpp"
#include "bioaware/runtime/finger_press.hpp"
#include "bioaware/runtime/fyd2_device.hpp"
#include "bioaware/runtime/fyd2_session.hpp"
#include "test_util.hpp"

namespace bioaware::runtime {
namespace {

using softness::defaultFyd2Model;
using softness::Fyd2Model;
using softness::SafetyStatus;

TEST(Sessions, ImprovedControllersMeetTheIssueFigures) {
  const Fyd2Model m = defaultFyd2Model();
  SessionOptions o;
  o.duration_s = 8.0, o.controller = Fyd2ControllerFamily::Improved, o.render_frames = false;
  const SessionResult s = runSession(m, o);
  EXPECT_GT(s.stiffness_samples, 500);
  EXPECT_LE(s.stiffness_rmse_N_per_mm, 0.05);
  EXPECT_EQ(s.safety, SafetyStatus::Ok);
  o.mode = ControlMode::Fa;
  for (double xi : {m.xi_specimen1_N_per_m4, m.xi_specimen2_N_per_m4}) {
    o.reference_SI = xi;
    const SessionResult f = runSession(m, o);
    EXPECT_GT(f.fa_pairs, 20);
    EXPECT_GE(f.within25_fraction, 0.95);
    EXPECT_LE(f.area_rmsep, 0.03);
  }
}

TEST(Sessions, ThesisControllerIsWorseThanTheImprovedOne) {
  const Fyd2Model m = defaultFyd2Model();
  SessionOptions o;
  o.duration_s = 3.0, o.render_frames = false;
  const double thesis = runSession(m, o).stiffness_rmse_N_per_mm;
  o.controller = Fyd2ControllerFamily::Improved;
  EXPECT_GT(thesis, 2.0 * runSession(m, o).stiffness_rmse_N_per_mm);
}

TEST(Sessions, ASessionIsTheFingerAndTheDevicesTick) {
  // The RMSE recomputed here from an independent loop over the same public pieces: a
  // simulated device, the finger-press profile and the metric's definition.
  const Fyd2Model m = defaultFyd2Model();
  for (auto family : {Fyd2ControllerFamily::Thesis, Fyd2ControllerFamily::Improved}) {
    SessionOptions o;
    o.duration_s = 2.0, o.controller = family, o.seed = 4;
    const SessionResult s = runSession(m, o);
    auto device = simulatedFyd2Device(m, family, 4, false);
    device->configure(ControlMode::Stiffness, m.sigma_ref_N_per_m);
    FingerPress finger(m.finger);
    finger.press(m.finger.max_force_N, FingerPress::kForever, m.finger.pause_s);
    DeviceReading r;
    double se = 0.0;
    int n = 0;
    for (long k = 0; k < long(std::ceil(o.duration_s / device->dt_s())); ++k) {
      device->tick(true, finger.step(r.force_N, device->dt_s()), r);
      if (r.t_s >= m.settle_s && r.depth_true_m >= m.stiffness_eval_min_depth_m) {
        const double e = (r.stiffness_true_N_per_m - m.sigma_ref_N_per_m) * 1e-3;
        se += e * e, ++n;
      }
    }
    ASSERT_GT(n, 100);
    EXPECT_EQ(s.stiffness_samples, n) << toString(family);
    EXPECT_DOUBLE_EQ(s.stiffness_rmse_N_per_mm, std::sqrt(se / n)) << toString(family);
  }
}

TEST(Sessions, AStopRequestEndsTheSessionEarly) {
  const Fyd2Model m = defaultFyd2Model();
  SessionOptions o;
  o.duration_s = 600.0;
  requestStop();
  const SessionResult s = runSession(m, o);
  clearStopRequest();
  EXPECT_TRUE(s.stopped);
  EXPECT_LE(s.log.t_s.size(), 1u);
}

TEST(Sessions, BadOptionsNameTheField) {
  const Fyd2Model m = defaultFyd2Model();
  SessionOptions o;
  o.duration_s = -1.0;
  test::expectInputError([&] { runSession(m, o); }, "duration_s", "-1");
  o.duration_s = 1.0, o.mode = ControlMode::Manual;
  test::expectInputError([&] { runSession(m, o); }, "mode", "manual");
  o.mode = ControlMode::Stiffness, o.reference_SI = -3.0;
  test::expectInputError([&] { runSession(m, o); }, "reference", "-3");
}

}  // namespace
}  // namespace bioaware::runtime
