// ftsense benchmarks: the ellipsoid closed form vs our Levenberg–Marquardt solver on the same
// wrenches, and the global calibration (SVD least squares) vs plain normal equations (LDLT).
#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <random>

#include "bioaware/ftsense/calibration.hpp"
#include "bioaware/ftsense/contact.hpp"
#include "paired.hpp"

namespace bioaware::bench {
namespace {

using namespace bioaware::ftsense;

struct ContactInputs {
  Surface surface;
  std::vector<Wrench> wrenches;
  ContactInputs() {
    Ellipsoid e;
    e.A = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix() *
          Eigen::Vector3d(1.0, 10.0 / 12.0, 0.5).asDiagonal();
    e.R_m = 0.01;
    surface.shape = e;
    surface.X_SF.p_SF = Eigen::Vector3d(0.001, -0.002, 0.003);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n;
    for (int i = 0; i < 256; ++i) {
      const Eigen::Vector3d u = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
      const Eigen::Vector3d c = surface.X_SF.p_SF + e.A.inverse() * (e.R_m * u);
      const Eigen::Vector3d nrm = surfaceNormal(surface, c);
      const Eigen::Vector3d f = -3.0 * nrm + 0.5 * nrm.unitOrthogonal();
      wrenches.push_back(wrenchFromContact(surface, c, f, 0.001 * n(rng)));
    }
  }
};

const ContactInputs& contactInputs() {
  static const ContactInputs in;
  return in;
}

struct CalibrationInputs {
  CalibrationDataset data;
  Vector6d fs;
  CalibrationInputs() {
    const SensorModel m = loadSensorModel(defaultSensorModelPath());
    std::mt19937_64 rng(4);
    data = simulateRig(m, {{1}, {2}, {3}, {4}, {5}, {6}}, 40, 0.8, Flange::Face, 6, rng);
    fs = m.full_scale;
  }
};

const CalibrationInputs& calibrationInputs() {
  static const CalibrationInputs in;
  return in;
}

}  // namespace

void registerFtsense() {
  add({"ftsense/contact_ellipsoid", "bioaware LM solver (contactIterative, same wrenches)",
       [](benchmark::State& state) {
         const auto& in = contactInputs();
         std::size_t i = 0;
         for (auto _ : state) {
           benchmark::DoNotOptimize(detectContact(in.surface, in.wrenches[i++ % in.wrenches.size()]));
         }
       },
       [](benchmark::State& state) {
         const auto& in = contactInputs();
         std::size_t i = 0;
         for (auto _ : state) {
           benchmark::DoNotOptimize(detectContactIterative(in.surface, in.wrenches[i++ % in.wrenches.size()]));
         }
       },
       {}});
  add({"ftsense/calibrate_global", "normal equations C^T = (X X^T)^-1 X W^T by Eigen LDLT (same data)",
       [](benchmark::State& state) {
         const auto& in = calibrationInputs();
         for (auto _ : state) {
           benchmark::DoNotOptimize(calibrate(in.data, {CalibrationMethod::Global, true, 6}, in.fs).C.data());
         }
       },
       [](benchmark::State& state) {
         const auto& in = calibrationInputs();
         for (auto _ : state) {
           Eigen::MatrixXd X(37, in.data.S.cols());
           X.topRows(36) = in.data.S;
           X.row(36).setOnes();
           const Eigen::MatrixXd Ct = (X * X.transpose()).ldlt().solve(X * in.data.W.transpose());
           benchmark::DoNotOptimize(Ct.data());
         }
       },
       {}});
}

}  // namespace bioaware::bench
