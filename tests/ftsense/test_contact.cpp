// Contact point detection: the issue's test vector, random surfaces and contacts solved
// back to the same point, the iterative solver against the closed forms, degenerate cases.
#include "bioaware/ftsense/contact.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "test_util.hpp"

using namespace bioaware::ftsense;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

struct Rng {
  std::mt19937 gen{12345};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  Vector3d unit() {
    std::normal_distribution<double> n;
    return Vector3d(n(gen), n(gen), n(gen)).normalized();
  }
  Matrix3d rotation() {
    return Eigen::AngleAxisd(uniform(0, 6.28), unit()).toRotationMatrix();
  }
  Pose pose() {
    Pose X;
    X.R_SF = rotation();
    X.p_SF_m = Vector3d(uniform(-0.03, 0.03), uniform(-0.03, 0.03), uniform(-0.03, 0.03));
    return X;
  }
  /// A force pressing into the surface of outward normal n, inside a friction cone mu = 0.8.
  Vector3d pressingForce(const Vector3d& n) {
    Vector3d t = unit();
    t -= t.dot(n) * n;
    t.normalize();
    const double fn = uniform(0.5, 10.0);
    return -fn * n + uniform(0.0, 0.8) * fn * t;
  }
};

Vector3d toSensor(const Pose& X, const Vector3d& p) { return X.R_SF * p + X.p_SF_m; }

Surface placed(const Shape& shape, const Pose& X) { return Surface{shape, X.p_SF_m, X.R_SF}; }

void expectRecovered(const Surface& s, const Vector3d& c, const Vector3d& f, double K, bool iterative = false) {
  const SensorWrench w = wrenchFromContact(s, c, f, K);
  const ContactResult r = iterative ? contactByIteration(s, w) : contact(s, w);
  ASSERT_TRUE(r.contact()) << describe(r.status) << " for " << shapeName(s.shape);
  EXPECT_LT((r.point_m - c).norm(), 1e-9) << shapeName(s.shape) << " got " << r.point_m.transpose()
                                       << " expected " << c.transpose();
  EXPECT_NEAR(r.normal_torque_Nm, K, 1e-9);
  EXPECT_LT((r.normal - surfaceNormal(s, c)).norm(), 1e-8);
  EXPECT_LT(r.force_N.dot(r.normal), 0.0);
}

}  // namespace

TEST(Contact, IssueTestVectorEllipsoid) {
  // Semi-axes (10, 12, 20) mm: A = diag(1/10, 1/12, 1/20) * R, R = 10 mm.
  Surface s;
  Ellipsoid e;
  e.R = 0.010;
  e.A = Vector3d(1.0 / 10, 1.0 / 12, 1.0 / 20).asDiagonal();
  e.A *= 10.0;
  s.shape = e;
  SensorWrench w;
  w.force_N = Vector3d(1, 0.5, -5);
  w.moment_Nm = Vector3d(-0.01, 0.02, 0.002);
  const ContactResult r = contact(s, w);
  ASSERT_TRUE(r.contact());
  EXPECT_TRUE(bioaware::test::matricesNear(r.point_m, Vector3d(0, 0, 0.020), 1e-12));
  EXPECT_NEAR(r.normal_torque_Nm, 0.002, 1e-12);
  EXPECT_TRUE(bioaware::test::matricesNear(r.normal, Vector3d(0, 0, 1), 1e-12));
  const ContactResult it = contactByIteration(s, w);
  ASSERT_TRUE(it.contact());
  EXPECT_LT((it.point_m - r.point_m).norm(), 1e-10);
  // The thesis's printed m = q + p x c would give the mirrored moment: that wrench is a
  // different contact (or none), so the convention matters.
  SensorWrench printed = w;
  printed.moment_Nm = Vector3d(0, 0, 0.002) + w.force_N.cross(Vector3d(0, 0, 0.020));
  const ContactResult wrong = contact(s, printed);
  EXPECT_TRUE(!wrong.contact() || (wrong.point_m - r.point_m).norm() > 1e-3);
}

TEST(Contact, RandomGeneralEllipsoidsAnyPose) {
  Rng rng;
  for (int trial = 0; trial < 300; ++trial) {
    Ellipsoid e;
    e.A = rng.rotation() * Vector3d(rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(0.5, 2)).asDiagonal() *
          rng.rotation();
    if (trial % 2) e.A += 0.3 * Matrix3d::Random();  // not symmetric, still invertible
    if (std::abs(e.A.determinant()) < 0.05) continue;
    e.R = rng.uniform(0.005, 0.03);
    Surface s = placed(e, rng.pose());
    const Vector3d cF = e.A.inverse() * (e.R * rng.unit());
    const Vector3d c = toSensor(s.pose(), cF);
    const Vector3d f = rng.pressingForce(surfaceNormal(s, c));
    expectRecovered(s, c, f, rng.uniform(-0.01, 0.01));
  }
}

TEST(Contact, RandomSpheresCylindersPlanes) {
  Rng rng;
  for (int trial = 0; trial < 200; ++trial) {
    const double r = rng.uniform(0.005, 0.03);
    {
      Surface s = placed(Sphere{r}, rng.pose());
      const Vector3d c = toSensor(s.pose(), r * rng.unit());
      expectRecovered(s, c, rng.pressingForce(surfaceNormal(s, c)), rng.uniform(-0.01, 0.01));
    }
    {
      const Vector3d a = rng.unit();
      Surface s = placed(Cylinder{r, a}, rng.pose());
      Vector3d radial = rng.unit();
      radial = (radial - radial.dot(a) * a).normalized();
      const Vector3d c = toSensor(s.pose(), r * radial + rng.uniform(-0.05, 0.05) * a);
      expectRecovered(s, c, rng.pressingForce(surfaceNormal(s, c)), rng.uniform(-0.01, 0.01));
    }
    {
      Plane p{rng.unit(), rng.uniform(-0.02, 0.02)};
      Surface s = placed(p, rng.pose());
      Vector3d t = rng.unit();
      t -= t.dot(p.normal) * p.normal;
      const Vector3d c = toSensor(s.pose(), p.offset_m * p.normal + rng.uniform(0, 0.03) * t);
      expectRecovered(s, c, rng.pressingForce(surfaceNormal(s, c)), rng.uniform(-0.01, 0.01));
    }
  }
}

TEST(Contact, IterativeSolverAgreesWithClosedForms) {
  Rng rng;
  for (int trial = 0; trial < 60; ++trial) {
    Ellipsoid e;
    e.A = Vector3d(rng.uniform(0.6, 1.6), rng.uniform(0.6, 1.6), rng.uniform(0.6, 1.6)).asDiagonal();
    e.A = rng.rotation() * e.A;
    e.R = rng.uniform(0.01, 0.03);
    Surface s = placed(e, rng.pose());
    const Vector3d c = toSensor(s.pose(), e.A.inverse() * (e.R * rng.unit()));
    const SensorWrench w = wrenchFromContact(s, c, rng.pressingForce(surfaceNormal(s, c)), rng.uniform(-0.005, 0.005));
    const ContactResult closed = contact(s, w), iter = contactByIteration(s, w);
    ASSERT_TRUE(closed.contact() && iter.contact());
    EXPECT_LT((closed.point_m - iter.point_m).norm(), 1e-9);
    EXPECT_NEAR(closed.normal_torque_Nm, iter.normal_torque_Nm, 1e-9);
    EXPECT_GT(iter.iterations, 0);
    // A superquadric with e1 = e2 = 1 is the axis-aligned ellipsoid.
    const Vector3d semi(rng.uniform(0.01, 0.03), rng.uniform(0.01, 0.03), rng.uniform(0.01, 0.03));
    Ellipsoid aligned;
    aligned.A = semi.cwiseInverse().asDiagonal();
    aligned.R = 1.0;
    const Surface se = placed(aligned, s.pose()), sq = placed(Superquadric{semi, 1.0, 1.0}, s.pose());
    const Vector3d c2 = toSensor(s.pose(), aligned.A.inverse() * rng.unit());
    const SensorWrench w2 = wrenchFromContact(se, c2, rng.pressingForce(surfaceNormal(se, c2)), 0.001);
    const ContactResult a = contact(se, w2), b = contact(sq, w2);
    ASSERT_TRUE(a.contact() && b.contact());
    EXPECT_LT((a.point_m - b.point_m).norm(), 1e-9);
  }
}

TEST(Contact, RandomSuperquadrics) {
  Rng rng;
  int solved = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Superquadric q{Vector3d(rng.uniform(0.01, 0.03), rng.uniform(0.01, 0.03), rng.uniform(0.01, 0.03)),
                   rng.uniform(0.2, 1.0), rng.uniform(0.2, 1.0)};
    Surface s = placed(q, rng.pose());
    // Barr's parametrisation; eta up to +-1.4 reaches close to the boxy edges.
    const double eta = rng.uniform(-1.4, 1.4), omega = rng.uniform(-3.1, 3.1);
    auto spow = [](double v, double e) { return (v < 0 ? -1.0 : 1.0) * std::pow(std::abs(v), e); };
    const Vector3d cF(q.semi_axes_m.x() * spow(std::cos(eta), q.e1) * spow(std::cos(omega), q.e2),
                      q.semi_axes_m.y() * spow(std::cos(eta), q.e1) * spow(std::sin(omega), q.e2),
                      q.semi_axes_m.z() * spow(std::sin(eta), q.e1));
    ASSERT_NEAR(surfaceFunction(q, cF, nullptr), 0.0, 1e-12);
    const Vector3d c = toSensor(s.pose(), cF);
    const Vector3d n = surfaceNormal(s, c);
    const Vector3d f = rng.pressingForce(n);  // anywhere in a friction cone mu = 0.8
    const double K = rng.uniform(-0.005, 0.005);
    const ContactResult r = contact(s, wrenchFromContact(s, c, f, K));
    ASSERT_TRUE(r.contact()) << describe(r.status) << " trial " << trial;
    EXPECT_LT((r.point_m - c).norm(), 1e-9) << "trial " << trial;
    EXPECT_NEAR(r.normal_torque_Nm, K, 1e-9);
    ++solved;
  }
  EXPECT_EQ(solved, 100);
}

TEST(Contact, DegenerateCasesAreResultsWithAReason) {
  Surface sphere{Sphere{0.02}};
  SensorWrench tiny;
  tiny.force_N = Vector3d(0, 0, -1e-3);
  EXPECT_EQ(contact(sphere, tiny).status, ContactStatus::ForceBelowThreshold);
  EXPECT_EQ(contactByIteration(sphere, tiny).status, ContactStatus::ForceBelowThreshold);

  // f.moment_Nm = 0 (K = 0): the contact is where the wrench axis enters the sphere.
  SensorWrench axial;
  axial.force_N = Vector3d(0, 0, -2);
  axial.moment_Nm = Vector3d(0.005, 0, 0).cross(axial.force_N);  // axis through x = 5 mm
  const ContactResult r = contact(sphere, axial);
  ASSERT_TRUE(r.contact());
  EXPECT_NEAR(r.normal_torque_Nm, 0.0, 1e-15);
  EXPECT_TRUE(bioaware::test::matricesNear(r.point_m, Vector3d(0.005, 0, std::sqrt(0.02 * 0.02 - 0.005 * 0.005)), 1e-12));

  // The axis misses the sphere and f.moment_Nm = 0: no contact can produce the wrench.
  SensorWrench miss;
  miss.force_N = Vector3d(0, 0, -2);
  miss.moment_Nm = Vector3d(0.05, 0, 0).cross(miss.force_N);
  EXPECT_EQ(contact(sphere, miss).status, ContactStatus::AxisMissesSurface);
  EXPECT_EQ(contactByIteration(sphere, miss).status, ContactStatus::AxisMissesSurface);
  Surface cyl{Cylinder{0.01, Vector3d::UnitZ()}};
  SensorWrench missCyl;
  missCyl.force_N = Vector3d(-2, 0, 0);
  missCyl.moment_Nm = Vector3d(0, 0.03, 0).cross(missCyl.force_N);
  EXPECT_EQ(contact(cyl, missCyl).status, ContactStatus::AxisMissesSurface);

  // A force along the cylinder's axis, or pulling away from a plane, does not press.
  SensorWrench along;
  along.force_N = Vector3d(0, 0, -3);
  EXPECT_EQ(contact(cyl, along).status, ContactStatus::NotPressing);
  Surface plane{Plane{Vector3d::UnitZ(), 0.01}};
  SensorWrench pull;
  pull.force_N = Vector3d(0.1, 0, 2);
  EXPECT_EQ(contact(plane, pull).status, ContactStatus::NotPressing);
  SensorWrench parallel;
  parallel.force_N = Vector3d(2, 0, 0);
  EXPECT_EQ(contact(plane, parallel).status, ContactStatus::NotPressing);

  // A singular ellipsoid is refused, not divided by.
  Ellipsoid flat;
  flat.A = Vector3d(1, 1, 0).asDiagonal();
  flat.R = 0.01;
  EXPECT_EQ(contact(Surface{flat}, axial).status, ContactStatus::InvalidSurface);
  for (auto s : {ContactStatus::Ok, ContactStatus::ForceBelowThreshold, ContactStatus::AxisMissesSurface,
                 ContactStatus::NotPressing, ContactStatus::NoConvergence, ContactStatus::InvalidSurface}) {
    EXPECT_GT(std::string(describe(s)).size(), 5u);
  }
}

TEST(Contact, ErrorGrowsWithTorqueNoise) {
  // Noise sensitivity: a torque error dm moves the centroid by about |dm| / |f|.
  Surface plane{Plane{Vector3d::UnitZ(), 0.01}};
  const Vector3d c(0.005, -0.003, 0.01), f(0.3, 0.2, -4.0);
  const SensorWrench w = wrenchFromContact(plane, c, f, 0.0);
  double previous = 0.0;
  for (double noise : {1e-5, 1e-4, 1e-3}) {
    SensorWrench noisy = w;
    noisy.moment_Nm += Vector3d(noise, -noise, 0);
    const ContactResult r = contact(plane, noisy);
    ASSERT_TRUE(r.contact());
    const double err = (r.point_m - c).norm();
    EXPECT_GT(err, previous);
    EXPECT_NEAR(err, std::sqrt(2.0) * noise / 4.0, 0.2 * std::sqrt(2.0) * noise / 4.0);
    previous = err;
  }
}
