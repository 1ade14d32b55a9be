// The fig. 6.21 contact experiment on a simulated Nano17 and on the simulated sensorized object.
#include "bioaware/ftsense/contact_experiment.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "bioaware/ftsense/contact.hpp"

namespace bioaware::ftsense {

std::vector<Eigen::Vector2d> fig621Points(double square_m) {
  const double h = 0.5 * square_m;
  return {{-h, -h}, {0, -h}, {h, -h}, {h, 0}, {h, h}, {0, h}, {-h, h}, {-h, 0}, {0, 0}};
}

namespace {

/// The wrench of one press at c on the plane z = height (outward normal +z), at the origin.
Vector6d pressWrench(const Eigen::Vector3d& c, const FingertipPress& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double fn = p.min_normal_N + (p.max_normal_N - p.min_normal_N) * u(rng);
  const double angle = 2.0 * M_PI * u(rng);
  const double ft = p.friction_ratio * fn * u(rng);
  const Eigen::Vector3d f(ft * std::cos(angle), ft * std::sin(angle), -fn);
  const double K = p.max_torsion_Nm * (2.0 * u(rng) - 1.0);
  Vector6d w;
  w.head<3>() = f;
  w.tail<3>() = c.cross(f) + K * Eigen::Vector3d::UnitZ();  // m = c x f + K n
  return w;
}

template <class Measure>
ContactExperiment run(double height, int perPoint, const FingertipPress& press, std::mt19937_64& rng,
                      Measure measure) {
  ContactExperiment out;
  const ContactSurface plane(Surface::plane(Eigen::Vector3d::UnitZ(), height));
  double sum = 0.0;
  for (const auto& xy : fig621Points()) {
    for (int k = 0; k < perPoint; ++k) {
      Touch t;
      t.target = Eigen::Vector3d(xy.x(), xy.y(), height);
      const Vector6d measured = measure(pressWrench(t.target, press, rng));
      const ContactResult r = contact(plane, {measured.head<3>(), measured.tail<3>()});
      t.contact = r.contact();
      t.estimate = r.point_m;
      if (t.contact) {
        t.error_m = (r.point_m - t.target).norm();
        sum += t.error_m;
        out.max_error_m = std::max(out.max_error_m, t.error_m);
      } else {
        ++out.missed;
      }
      out.touches.push_back(t);
    }
  }
  const int found = static_cast<int>(out.touches.size()) - out.missed;
  out.mean_error_m = found ? sum / found : NAN;
  return out;
}

}  // namespace

Vector6d readFaceWrench(const SensorModel& model, const Calibration& cal, int face, const Vector6d& w_face,
                        std::mt19937_64* rng) {
  const Eigen::VectorXd w36 = faceWrenches(model, {face}, {w_face}, Flange::Face, model.flange_face);
  const Eigen::VectorXd est = estimateWrenches(cal, gaugeReadings(model, w36, rng));
  return Vector6d(est.segment<6>(6 * (face - 1)));
}

ContactExperiment runNano17Experiment(const Nano17Model& nano, int perPoint, const FingertipPress& press,
                                      std::mt19937_64& rng) {
  return run(nano.patch_height_m, perPoint, press, rng,
             [&](const Vector6d& w) { return nano17Reading(nano, w, rng); });
}

ContactExperiment runSensorizedObjectExperiment(const SensorModel& model, const Calibration& cal, int face,
                                                int perPoint, const FingertipPress& press, std::mt19937_64& rng) {
  return run(model.patch_thickness_m, perPoint, press, rng,
             [&](const Vector6d& w) { return readFaceWrench(model, cal, face, w, &rng); });
}

}  // namespace bioaware::ftsense
