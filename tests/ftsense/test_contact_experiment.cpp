// The fig. 6.21 experiment: the nine points, and errors that vanish without noise and stay
// small with the models' noise.
#include "bioaware/ftsense/contact_experiment.hpp"

#include <gtest/gtest.h>

using namespace bioaware::ftsense;

TEST(ContactExperiment, NinePointsOnThe26mmSquare) {
  const auto p = fig621Points();
  ASSERT_EQ(p.size(), 9u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_NEAR(p[i].cwiseAbs().maxCoeff(), 0.013, 1e-15);
  EXPECT_EQ(p[8].norm(), 0.0);
}

TEST(ContactExperiment, Nano17AndSensorizedObject) {
  std::mt19937_64 rng(9);
  Nano17Model nano = loadNano17Model(std::string(BIOAWARE_SOURCE_DIR) + "/models/sensors/ati_nano17.yaml");
  const ContactExperiment a = runNano17Experiment(nano, 5, {}, rng);
  EXPECT_EQ(a.touches.size(), 45u);
  EXPECT_EQ(a.missed, 0);
  EXPECT_LT(a.mean_error_m, 1e-3);
  EXPECT_GT(a.mean_error_m, 0.0);

  SensorModel m = loadSensorModel(defaultSensorModelPath());
  const Calibration cal = calibrate(simulateRig(m, {{1}, {2}, {3}, {4}, {5}, {6}}, 40, 0.8, Flange::Face, 6, rng),
                                    {CalibrationMethod::Global, true, 6}, m.full_scale);
  const ContactExperiment b = runSensorizedObjectExperiment(m, cal, 5, 5, {}, rng);
  EXPECT_EQ(b.missed, 0);
  EXPECT_LT(b.mean_error_m, 1e-3);  // the goal
  // Noise-free sensor and rig: the calibration is exact and so is the contact point.
  m.noise_counts = 0.0;
  m.reference_noise_N = m.reference_noise_Nm = 0.0;
  const Calibration exact = calibrate(simulateRig(m, {{1}, {2}, {3}, {4}, {5}, {6}}, 40, 0.8, Flange::Face, 6, rng),
                                      {CalibrationMethod::Global, true, 6}, m.full_scale);
  EXPECT_LT(runSensorizedObjectExperiment(m, exact, 5, 2, {}, rng).max_error_m, 1e-9);
}
