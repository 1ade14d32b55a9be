// The fig. 6.21 experiment: the nine points, and errors that vanish without noise and stay
// small with the models' noise.
#include "bioaware/ftsense/contact_experiment.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "bioaware/ftsense/contact.hpp"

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

TEST(ContactExperiment, CurvedPatchesOfFig62ThroughTheCalibratedObject) {
  SensorModel m = loadSensorModel(defaultSensorModelPath());
  std::mt19937_64 rng(10);
  const Calibration cal = calibrate(simulateRig(m, {{1}, {2}, {3}, {4}, {5}, {6}}, 40, 0.8, Flange::Face, 6, rng),
                                    {CalibrationMethod::Global, true, 6}, m.full_scale);
  for (PatchShape shape : {PatchShape::Cube, PatchShape::Sphere, PatchShape::Ellipsoid}) {
    for (int face : {1, 3, 5}) {
      const Surface patch = patchSurface(m, face, shape);
      // The point of the patch straight above the face centre, and one 8 mm aside.
      for (double x : {0.0, 0.008}) {
        Eigen::Vector3d c(x, 0.0, 0.0);
        // walk up the face normal to the surface (S changes sign once above the face)
        double lo = 0.0, hi = 0.06;
        for (int k = 0; k < 80; ++k) {
          const double mid = 0.5 * (lo + hi);
          const Eigen::Vector3d p(x, 0.0, mid);
          const Eigen::Vector3d pF = patch.rotation.transpose() * (p - patch.center_m);
          (surfaceFunction(patch.shape, pF, nullptr) < 0.0 ? lo : hi) = mid;
        }
        c.z() = 0.5 * (lo + hi);
        const Eigen::Vector3d n = surfaceNormal(patch, c);
        const Eigen::Vector3d f = -2.0 * n + 0.4 * n.unitOrthogonal();
        const SensorWrench w = wrenchFromContact(patch, c, f, 2e-4);
        Vector6d w6;
        w6 << w.force_N, w.moment_Nm;
        const Vector6d read = readFaceWrench(m, cal, face, w6, &rng);
        const ContactResult r = contact(patch, {read.head<3>(), read.tail<3>()});
        ASSERT_TRUE(r.contact()) << describe(r.status);
        EXPECT_LT((r.point_m - c).norm(), 1e-3) << "face " << face;
      }
    }
  }
  // The sphere patch seen from face 5 is the sphere centred 23 mm below the face.
  const Surface s5 = patchSurface(m, 5, PatchShape::Sphere);
  EXPECT_TRUE(s5.center_m.isApprox(Eigen::Vector3d(0, 0, -0.023), 1e-12));
}
