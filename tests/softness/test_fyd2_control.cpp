// FYD-2 device, safety and controllers: the motors follow commands, the supervisor clamps and
// stops, the sessions reach the figures the issue asks of the improved controllers.
#include <gtest/gtest.h>

#include "bioaware/core/stop.hpp"

#include <cmath>
#include <numbers>

#include "bioaware/softness/fyd2_session.hpp"
#include "test_util.hpp"

namespace bioaware::softness {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Fyd2Simulator, MotorsReachTheCommandAndForceFollowsTheFabric) {
  const Fyd2Model m = defaultFyd2Model();
  Fyd2Simulator sim(m, 3, false);
  sim.commandStretch(45 * kDeg);
  for (int k = 0; k < 1000; ++k) sim.tick();
  EXPECT_NEAR(0.5 * (sim.truth().theta1 - sim.truth().theta2), 45 * kDeg, 0.2 * kDeg);
  EXPECT_NEAR(sim.truth().theta1, -sim.truth().theta2, 0.2 * kDeg);  // symmetric stretch (ch. 5.1)
  sim.setFingerDepth(5e-3);
  const Fyd2Reading r = sim.tick();
  const double lambda = m.lambda.at(45 * kDeg);
  EXPECT_NEAR(sim.truth().force, lambda * 25e-6, 0.02 * lambda * 25e-6);  // (5.1)
  EXPECT_NEAR(r.force, sim.truth().force, 5 * m.load_cell_noise);
}

TEST(Fyd2Simulator, CameraDeliversSegmentedFramesAfterTheLatency) {
  const Fyd2Model m = defaultFyd2Model();
  Fyd2Simulator sim(m, 4, true);
  sim.setFingerDepth(12e-3);
  int frames = 0;
  double last_latency = 0.0, area = 0.0;
  for (int k = 0; k < 500; ++k) {
    const Fyd2Reading& r = sim.tick();
    if (r.frame_ready) ++frames, last_latency = r.t - r.frame_capture_t, area = r.area;
  }
  EXPECT_NEAR(frames, (0.5 - m.camera_latency) * m.frame_rate, 2);
  EXPECT_NEAR(last_latency, m.camera_latency, 1.5e-3);
  EXPECT_NEAR(area, sim.truth().area, 0.02 * sim.truth().area);
}

TEST(Safety, ClampsAndRateLimitsCommands) {
  const Fyd2Model m = defaultFyd2Model();
  SafetySupervisor s(m);
  Fyd2Reading r;
  r.stretch_measured = 30 * kDeg, r.force_fresh = true;
  double c = s.filter(30 * kDeg, r, 1e-3);
  EXPECT_NEAR(c, 30 * kDeg, 1e-12);
  r.t = 1e-3;
  c = s.filter(1e3, r, 1e-3);  // absurd request: rate-limited step
  EXPECT_NEAR(c, 30 * kDeg + m.max_stretch_rate * 1e-3, 1e-12);
  for (int k = 2; k < 2000; ++k) r.t = k * 1e-3, c = s.filter(1e3, r, 1e-3);
  EXPECT_NEAR(c, m.stretch_max, 1e-12);  // clamped to the characterized range
  c = s.filter(std::nan(""), r, 1e-3);
  EXPECT_NEAR(c, m.stretch_max, 1e-12);  // a NaN request keeps the last command
  EXPECT_EQ(s.status(), SafetyStatus::ok);
}

TEST(Safety, OverrangeRelaxesTheFabricAndLatches) {
  const Fyd2Model m = defaultFyd2Model();
  Fyd2Simulator sim(m, 5, false);
  SafetySupervisor s(m);
  sim.commandStretch(60 * kDeg);
  for (int k = 0; k < 800; ++k) sim.tick();
  sim.addExternalForce(9.0);  // more than the 7.65 N range
  double c = 0.0;
  for (int k = 0; k < 5; ++k) c = s.filter(60 * kDeg, sim.tick(), sim.dt());
  EXPECT_EQ(s.status(), SafetyStatus::overrange);
  EXPECT_NEAR(c, m.stretch_min, 1e-12);
  sim.addExternalForce(0.0);
  c = s.filter(60 * kDeg, sim.tick(), sim.dt());
  EXPECT_EQ(s.status(), SafetyStatus::overrange);  // latched
  EXPECT_NEAR(c, m.stretch_min, 1e-12);
  s.reset();
  s.filter(60 * kDeg, sim.tick(), sim.dt());
  EXPECT_EQ(s.status(), SafetyStatus::ok);
}

TEST(Safety, SilentLoadCellHoldsTheMotors) {
  const Fyd2Model m = defaultFyd2Model();
  Fyd2Simulator sim(m, 6, false);
  SafetySupervisor s(m);
  double c = 0.0;
  for (int k = 0; k < 300; ++k) sim.commandStretch(s.filter(40 * kDeg, sim.tick(), sim.dt()));
  sim.silenceLoadCell(true);
  double held = -1.0, silent_at = -1.0;
  for (int k = 0; k < 200; ++k) {
    const Fyd2Reading& r = sim.tick();
    sim.commandStretch(c = s.filter(80 * kDeg, r, sim.dt()));
    if (held < 0.0 && s.status() == SafetyStatus::load_cell_silent) held = c, silent_at = r.t;
  }
  EXPECT_EQ(s.status(), SafetyStatus::load_cell_silent);
  EXPECT_NEAR(silent_at - 0.3, m.silent_timeout, 3e-3);  // detected after the timeout
  EXPECT_LT(held, 80 * kDeg - 5 * kDeg);                 // before the request was reached
  EXPECT_DOUBLE_EQ(c, held);                             // and held since
  EXPECT_STREQ(toString(s.status()), "load_cell_silent");
}

TEST(Safety, NonFiniteReadingsCountAsSilence) {
  const Fyd2Model m = defaultFyd2Model();
  SafetySupervisor s(m);
  Fyd2Reading r;
  r.stretch_measured = 30 * kDeg, r.force_fresh = true, r.force = 1.0;
  double c = s.filter(30 * kDeg, r, 1e-3);
  r.force = std::nan("");
  for (int k = 1; k < 100; ++k) r.t = k * 1e-3, c = s.filter(60 * kDeg, r, 1e-3);
  EXPECT_EQ(s.status(), SafetyStatus::load_cell_silent);
  EXPECT_NEAR(c, 30 * kDeg, 1e-12);  // held where the encoders say the motors are
}

TEST(Controllers, DepthEstimatorInvertsTheCharacterization) {
  const Fyd2Model m = defaultFyd2Model();
  DepthEstimator e(m);
  Fyd2Reading r;
  r.stretch_measured = 50 * kDeg, r.force_fresh = true;
  const double lambda = m.lambda.at(r.stretch_measured);
  for (int k = 0; k < 100; ++k) {
    r.t = k * 1e-3;
    const double d = 2e-3 + 0.03 * r.t;  // 30 mm/s
    r.force = lambda * d * d;
    e.update(r);
  }
  EXPECT_NEAR(e.depth(), 2e-3 + 0.03 * 0.099, 1e-9);
  EXPECT_NEAR(e.rate(), 0.03, 0.003);
  EXPECT_NEAR(e.depthAt(0.050), 2e-3 + 0.03 * 0.050, 1e-9);
}

TEST(Controllers, ImprovedStiffnessFeedForwardInvertsTheTable) {
  const Fyd2Model m = defaultFyd2Model();
  ImprovedStiffnessController c(m, 1000.0, 0.0, 0.0);
  Fyd2Reading r;
  r.stretch_measured = 50 * kDeg, r.force_fresh = true;
  const double d = 6e-3;
  r.force = m.lambda.at(r.stretch_measured) * d * d;
  const double theta = c.step(r);
  EXPECT_NEAR(2.0 * m.lambda.at(theta) * d, 1000.0, 1e-6);  // sigma_r reached at this depth
}

TEST(Sessions, ImprovedControllersMeetTheIssueFigures) {
  const Fyd2Model m = defaultFyd2Model();
  SessionOptions o;
  o.duration_s = 8.0, o.improved = true, o.render_frames = false;
  const SessionResult s = runSession(m, o);
  EXPECT_GT(s.stiffness_samples, 500);
  EXPECT_LE(s.stiffness_rmse_N_per_mm, 0.05);
  EXPECT_EQ(s.safety, SafetyStatus::ok);
  o.mode = TrackingMode::fa;
  for (double xi : {m.xi_specimen1, m.xi_specimen2}) {
    o.reference = xi;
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
  o.improved = true;
  EXPECT_GT(thesis, 2.0 * runSession(m, o).stiffness_rmse_N_per_mm);
}

TEST(Sessions, AStopRequestEndsTheSessionAtTheNextTick) {
  const Fyd2Model m = defaultFyd2Model();
  SessionOptions o;
  o.duration_s = 600.0, o.render_frames = false;  // ten minutes simulated: far beyond a test
  int calls = 0;
  o.progress = [&](double) {
    if (++calls == 2) requestStop();  // as SIGTERM would, one percent in
  };
  const SessionResult r = runSession(m, o);
  clearStopRequest();
  EXPECT_TRUE(r.stopped);
  ASSERT_FALSE(r.log.t.empty());
  EXPECT_LT(r.log.t.back(), 0.02 * o.duration_s);
}

TEST(Sessions, BadOptionsNameTheField) {
  const Fyd2Model m = defaultFyd2Model();
  SessionOptions o;
  o.duration_s = -1.0;
  test::expectInputError([&] { runSession(m, o); }, "duration_s", "-1");
}

}  // namespace
}  // namespace bioaware::softness
