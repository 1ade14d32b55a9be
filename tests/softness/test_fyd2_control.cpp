// FYD-2 simulator, safety and controllers: the motors follow commands, the supervisor clamps and
// stops, the controllers invert the characterization and take their laws from the model.
#include <gtest/gtest.h>

#include "bioaware/core/stop.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>

#include "bioaware/softness/fyd2_control.hpp"
#include "bioaware/softness/fyd2_safety.hpp"
#include "bioaware/softness/model_text.hpp"
#include "test_util.hpp"

namespace bioaware::softness {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Fyd2Simulator, MotorsReachTheCommandAndForceFollowsTheFabric) {
  const Fyd2Model m = defaultFyd2Model();
  Fyd2Simulator sim(m, 3, false);
  sim.commandStretch(45 * kDeg);
  for (int k = 0; k < 1000; ++k) sim.tick();
  EXPECT_NEAR(0.5 * (sim.truth().theta1_rad - sim.truth().theta2_rad), 45 * kDeg, 0.2 * kDeg);
  EXPECT_NEAR(sim.truth().theta1_rad, -sim.truth().theta2_rad, 0.2 * kDeg);  // symmetric stretch (ch. 5.1)
  sim.setFingerDepth(5e-3);
  const Fyd2Reading r = sim.tick();
  const double lambda = m.lambda.at(45 * kDeg);
  EXPECT_NEAR(sim.truth().force_N, lambda * 25e-6, 0.02 * lambda * 25e-6);  // (5.1)
  EXPECT_NEAR(r.force_N, sim.truth().force_N, 5 * m.load_cell_noise_N);
}

TEST(Fyd2Simulator, ByThetaTheRealAreaIsTable51sCfTimesTheModel) {
  Fyd2Model m = defaultFyd2Model();
  m.area_correction_source = AreaCorrectionSource::ByTheta;
  // At 65 deg table 5.1's C.F. is halfway between 5 (60 deg) and 6 (70 deg).
  Fyd2Simulator sim(m, 3, false);
  sim.commandStretch(65 * kDeg);
  for (int k = 0; k < 1000; ++k) sim.tick();
  sim.setFingerDepth(6e-3);
  sim.tick();
  const double stretch = 0.5 * (sim.truth().theta1_rad - sim.truth().theta2_rad);
  const double cf = 5.0 + (stretch / kDeg - 60.0) / 10.0 * (6.0 - 5.0);
  EXPECT_NEAR(stretch, 65 * kDeg, 0.2 * kDeg);
  EXPECT_NEAR(sim.truth().area_m2, cf * modelContactArea(6e-3, m.finger_radius_m, m.half_length_m), 1e-12);
  // The constant plant: 3.325 times the model at any stretch.
  m.area_correction_source = AreaCorrectionSource::Constant;
  Fyd2Simulator flat(m, 3, false);
  flat.commandStretch(65 * kDeg);
  for (int k = 0; k < 1000; ++k) flat.tick();
  flat.setFingerDepth(6e-3);
  flat.tick();
  EXPECT_NEAR(flat.truth().area_m2, 3.325 * modelContactArea(6e-3, m.finger_radius_m, m.half_length_m), 1e-12);
}

TEST(Fyd2Simulator, CameraDeliversSegmentedFramesAfterTheLatency) {
  const Fyd2Model m = defaultFyd2Model();
  Fyd2Simulator sim(m, 4, true);
  sim.setFingerDepth(12e-3);
  int frames = 0;
  double last_latency = 0.0, area = 0.0;
  for (int k = 0; k < 500; ++k) {
    const Fyd2Reading& r = sim.tick();
    if (r.frame_ready) ++frames, last_latency = r.t_s - r.frame_capture_t_s, area = r.area_m2;
  }
  EXPECT_NEAR(frames, (0.5 - m.camera_latency_s) * m.frame_rate_hz, 2);
  EXPECT_NEAR(last_latency, m.camera_latency_s, 1.5e-3);
  EXPECT_NEAR(area, sim.truth().area_m2, 0.02 * sim.truth().area_m2);
}

TEST(Safety, ClampsAndRateLimitsCommands) {
  const Fyd2Model m = defaultFyd2Model();
  SafetySupervisor s(m);
  Fyd2Reading r;
  r.stretch_measured_rad = 30 * kDeg, r.force_fresh = true;
  double c = s.filter(30 * kDeg, r, 1e-3);
  EXPECT_NEAR(c, 30 * kDeg, 1e-12);
  r.t_s = 1e-3;
  c = s.filter(1e3, r, 1e-3);  // absurd request: rate-limited step
  EXPECT_NEAR(c, 30 * kDeg + m.max_stretch_rate_rad_per_s * 1e-3, 1e-12);
  for (int k = 2; k < 2000; ++k) r.t_s = k * 1e-3, c = s.filter(1e3, r, 1e-3);
  EXPECT_NEAR(c, m.stretch_max_rad, 1e-12);  // clamped to the characterized range
  c = s.filter(std::nan(""), r, 1e-3);
  EXPECT_NEAR(c, m.stretch_max_rad, 1e-12);  // a NaN request keeps the last command
  EXPECT_EQ(s.status(), SafetyStatus::Ok);
}

TEST(Safety, OverrangeRelaxesTheFabricAndLatches) {
  const Fyd2Model m = defaultFyd2Model();
  Fyd2Simulator sim(m, 5, false);
  SafetySupervisor s(m);
  sim.commandStretch(60 * kDeg);
  for (int k = 0; k < 800; ++k) sim.tick();
  sim.addExternalForce(9.0);  // more than the 7.65 N range
  double c = 0.0;
  for (int k = 0; k < 5; ++k) c = s.filter(60 * kDeg, sim.tick(), sim.dt_s());
  EXPECT_EQ(s.status(), SafetyStatus::Overrange);
  EXPECT_NEAR(c, m.stretch_min_rad, 1e-12);
  sim.addExternalForce(0.0);
  c = s.filter(60 * kDeg, sim.tick(), sim.dt_s());
  EXPECT_EQ(s.status(), SafetyStatus::Overrange);  // latched
  EXPECT_NEAR(c, m.stretch_min_rad, 1e-12);
  s.reset();
  s.filter(60 * kDeg, sim.tick(), sim.dt_s());
  EXPECT_EQ(s.status(), SafetyStatus::Ok);
}

TEST(Safety, SilentLoadCellHoldsTheMotors) {
  const Fyd2Model m = defaultFyd2Model();
  Fyd2Simulator sim(m, 6, false);
  SafetySupervisor s(m);
  double c = 0.0;
  for (int k = 0; k < 300; ++k) sim.commandStretch(s.filter(40 * kDeg, sim.tick(), sim.dt_s()));
  sim.silenceLoadCell(true);
  double held = -1.0, silent_at = -1.0;
  for (int k = 0; k < 200; ++k) {
    const Fyd2Reading& r = sim.tick();
    sim.commandStretch(c = s.filter(80 * kDeg, r, sim.dt_s()));
    if (held < 0.0 && s.status() == SafetyStatus::LoadCellSilent) held = c, silent_at = r.t_s;
  }
  EXPECT_EQ(s.status(), SafetyStatus::LoadCellSilent);
  EXPECT_NEAR(silent_at - 0.3, m.silent_timeout_s, 3e-3);  // detected after the timeout
  EXPECT_LT(held, 80 * kDeg - 5 * kDeg);                 // before the request was reached
  EXPECT_DOUBLE_EQ(c, held);                             // and held since
  EXPECT_STREQ(toString(s.status()), "load_cell_silent");
}

TEST(Safety, NonFiniteReadingsCountAsSilence) {
  const Fyd2Model m = defaultFyd2Model();
  SafetySupervisor s(m);
  Fyd2Reading r;
  r.stretch_measured_rad = 30 * kDeg, r.force_fresh = true, r.force_N = 1.0;
  double c = s.filter(30 * kDeg, r, 1e-3);
  r.force_N = std::nan("");
  for (int k = 1; k < 100; ++k) r.t_s = k * 1e-3, c = s.filter(60 * kDeg, r, 1e-3);
  EXPECT_EQ(s.status(), SafetyStatus::LoadCellSilent);
  EXPECT_NEAR(c, 30 * kDeg, 1e-12);  // held where the encoders say the motors are
}

TEST(Controllers, DepthEstimatorInvertsTheCharacterization) {
  const Fyd2Model m = defaultFyd2Model();
  DepthEstimator e(m);
  Fyd2Reading r;
  r.stretch_measured_rad = 50 * kDeg, r.force_fresh = true;
  const double lambda = m.lambda.at(r.stretch_measured_rad);
  for (int k = 0; k < 100; ++k) {
    r.t_s = k * 1e-3;
    const double d = 2e-3 + 0.03 * r.t_s;  // 30 mm/s
    r.force_N = lambda * d * d;
    e.update(r);
  }
  EXPECT_NEAR(e.depth_m(), 2e-3 + 0.03 * 0.099, 1e-9);
  EXPECT_NEAR(e.rate_m_per_s(), 0.03, 0.003);
  EXPECT_NEAR(e.depthAt_m(0.050), 2e-3 + 0.03 * 0.050, 1e-9);
}

TEST(Controllers, ImprovedStiffnessFeedForwardInvertsTheTable) {
  Fyd2Model m = defaultFyd2Model();
  m.improved.lead_s = 0.0, m.improved.trim_gain_per_s = 0.0;  // the bare feed-forward
  ImprovedStiffnessController c(m, 1000.0, 1e-3);
  Fyd2Reading r;
  r.stretch_measured_rad = 50 * kDeg, r.force_fresh = true;
  const double d = 6e-3;
  r.force_N = m.lambda.at(r.stretch_measured_rad) * d * d;
  const double theta = c.step(r);
  EXPECT_NEAR(2.0 * m.lambda.at(theta) * d, 1000.0, 1e-6);  // sigma_r reached at this depth
}


TEST(ThesisPi, TheDeclaredFormsAgainstTheirClosedForms) {
  // A constant error e from u_0: incremental per sample gives u_k = u_0 + k P e + I e k(k+1)/2;
  // positional per second gives u_k = u_0 + P e + I e k Ts (commands in degrees, well inside).
  Fyd2PiSpec spec;
  spec.P = 0.5, spec.I = 0.02, spec.command_unit = Fyd2PiSpec::CommandUnit::Deg;
  const double lo = 0.0, hi = 170 * kDeg, u0_deg = 40.0, e = 0.3, ts = 0.01;
  for (auto form : {Fyd2PiSpec::DiscreteForm::Incremental, Fyd2PiSpec::DiscreteForm::Positional}) {
    for (auto base : {Fyd2PiSpec::IntegralTimeBase::PerSample, Fyd2PiSpec::IntegralTimeBase::PerSecond}) {
      spec.form = form, spec.integral = base;
      ThesisPi pi(spec, lo, hi, ts);
      pi.start(u0_deg * kDeg);
      const double h = base == Fyd2PiSpec::IntegralTimeBase::PerSecond ? ts : 1.0;
      for (int k = 1; k <= 20; ++k) {
        const double u = pi.step(e) / kDeg;
        const double want = form == Fyd2PiSpec::DiscreteForm::Incremental
                                ? u0_deg + k * spec.P * e + spec.I * e * h * k * (k + 1) / 2.0
                                : u0_deg + spec.P * e + spec.I * e * h * k;
        ASSERT_NEAR(u, want, 1e-9) << toString(form) << " " << toString(base) << " k=" << k;
      }
    }
  }
  // Radians as the command unit: the same numbers, read as radians.
  spec.command_unit = Fyd2PiSpec::CommandUnit::Rad, spec.form = Fyd2PiSpec::DiscreteForm::Positional;
  spec.integral = Fyd2PiSpec::IntegralTimeBase::PerSample;
  ThesisPi rad(spec, lo, hi, ts);
  rad.start(1.0);
  EXPECT_NEAR(rad.step(e), 1.0 + spec.P * e + spec.I * e, 1e-12);
}

TEST(ThesisPi, NoIntegrationWhileClamped) {
  Fyd2PiSpec spec;
  spec.P = 1.0, spec.I = 1.0, spec.command_unit = Fyd2PiSpec::CommandUnit::Rad;
  ThesisPi pi(spec, 0.0, 1.0, 1e-2);
  pi.start(0.9);
  for (int k = 0; k < 50; ++k) EXPECT_DOUBLE_EQ(pi.step(1.0), 1.0);  // saturated high
  // The integral did not wind up: one step of the opposite error leaves the top at once.
  EXPECT_LT(pi.step(-1.0), 1.0);
}

TEST(ThesisPi, ErrorUnits) {
  Fyd2PiSpec s;
  s.error_unit = Fyd2PiSpec::ErrorUnit::NPerMm;
  EXPECT_DOUBLE_EQ(piError(s, 1000.0, 400.0), 0.6);  // N/m in, N/mm out
  s.error_unit = Fyd2PiSpec::ErrorUnit::NPerM;
  EXPECT_DOUBLE_EQ(piError(s, 1000.0, 400.0), 600.0);
  s.error_unit = Fyd2PiSpec::ErrorUnit::NPerMm4;
  EXPECT_DOUBLE_EQ(piError(s, 7.3e7, 7.0e7), 3.0e6 * 1e-12);
  s.error_unit = Fyd2PiSpec::ErrorUnit::Relative;
  EXPECT_DOUBLE_EQ(piError(s, 8.0, 6.0), 0.25);
}

TEST(ThesisPi, TheModelFileDeclaresTheLoop) {
  // The controllers read their law from the model only: a positional loop in the file is a
  // positional controller, with no code change.
  const std::string path = std::string(BIOAWARE_SOURCE_DIR) + "/models/softness/fyd2.yaml";
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Fyd2Model thesis = parseFyd2Model(text, "fyd2.yaml");
  EXPECT_EQ(thesis.thesis_stiffness.form, Fyd2PiSpec::DiscreteForm::Incremental);
  EXPECT_EQ(thesis.thesis_stiffness.error_unit, Fyd2PiSpec::ErrorUnit::NPerMm);
  EXPECT_EQ(thesis.thesis_fa.error_unit, Fyd2PiSpec::ErrorUnit::Relative);
  EXPECT_DOUBLE_EQ(thesis.thesis_stiffness.P, 1.0);
  EXPECT_DOUBLE_EQ(thesis.thesis_stiffness.I, 0.01);
  EXPECT_DOUBLE_EQ(thesis.improved.lead_s, 0.0175);
  EXPECT_DOUBLE_EQ(thesis.improved.trim_gain_per_s, 1.0);
  const auto edit = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto pos = t.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return t.replace(pos, from.size(), to);
  };
  const Fyd2Model positional = parseFyd2Model(edit("discrete_form: incremental   #", "discrete_form: positional   #"), "edited");
  EXPECT_EQ(positional.thesis_stiffness.form, Fyd2PiSpec::DiscreteForm::Positional);
  Fyd2Reading r;
  r.stretch_measured_rad = 30 * kDeg, r.force_fresh = true, r.force_N = 0.0;
  ThesisStiffnessController a(thesis, 1000.0, 0.01), b(positional, 1000.0, 0.01);
  a.step(r), b.step(r);
  // No contact: sigma_a = 0, e = 1 N/mm every step. Incremental runs away, positional does not.
  EXPECT_NEAR(a.step(r) / kDeg, 30.0 + 2 * 1.0 + 0.01 * 3.0, 1e-9);
  EXPECT_NEAR(b.step(r) / kDeg, 30.0 + 1.0 + 0.01 * 2.0, 1e-9);
  test::expectInputError([&] { parseFyd2Model(edit("error_unit: N_per_mm ", "error_unit: N_per_mm4 "), "edited"); },
                         "control.thesis_stiffness.error_unit", "N_per_mm4");
  test::expectInputError([&] { parseFyd2Model(edit("discrete_form: incremental   #", "discrete_form: zoh   #"), "edited"); },
                         "control.thesis_stiffness.discrete_form", "incremental | positional");
}

}  // namespace
}  // namespace bioaware::softness
