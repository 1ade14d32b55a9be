// The force split and the status codes of every result, the compiled closed forms against the
// general ellipsoid path, ellipsoids from semi-axes, and pure forces (no torsion) on every shape.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "bioaware/ftsense/contact.hpp"
#include "test_util.hpp"

using namespace bioaware::ftsense;
using Eigen::Matrix3d;
using Eigen::Vector3d;

TEST(ContactSplit, NormalTangentialTorsionAndCone) {
  const Surface s = Surface::sphere(0.015, Vector3d(0.001, 0.002, 0.003));
  const Vector3d n = Vector3d(0.2, -0.4, 0.9).normalized();
  const Vector3d t = n.unitOrthogonal();
  const Vector3d c = s.center_m + 0.015 * n;
  for (double mu : {0.3, 0.7}) {
    ContactOptions o;
    o.friction_coefficient = mu;
    const Vector3d f = -2.5 * n + 1.25 * t;  // f_n = 2.5 N, f_t = 1.25 N: ratio 0.5
    const ContactResult r = contact(s, wrenchFromContact(s, c, f, -3e-4), o);
    ASSERT_TRUE(r.contact());
    EXPECT_NEAR(r.normal_force_N, 2.5, 1e-12);
    EXPECT_NEAR(r.tangential_force_N, 1.25, 1e-12);
    EXPECT_NEAR(r.friction_ratio, 0.5, 1e-12);
    EXPECT_NEAR(r.normal_torque_Nm, -3e-4, 1e-15);
    EXPECT_NEAR(r.torsion_Nm, 3e-4, 1e-15);
    ASSERT_TRUE(r.inside_friction_cone.has_value());
    EXPECT_EQ(*r.inside_friction_cone, mu > 0.5);
    EXPECT_EQ(r.indentation_m, 0.0);
    EXPECT_LT(r.residual, 1e-14);
  }
  EXPECT_FALSE(contact(s, SensorWrench{-n, c.cross(-n)}).inside_friction_cone.has_value());  // no mu given
}

TEST(ContactSplit, StatusWordsAreSnakeCase) {
  const std::pair<ContactStatus, const char*> words[] = {
      {ContactStatus::Ok, "ok"},
      {ContactStatus::ForceBelowThreshold, "force_below_threshold"},
      {ContactStatus::AxisMissesSurface, "axis_misses_surface"},
      {ContactStatus::NotPressing, "not_pressing"},
      {ContactStatus::NoConvergence, "no_convergence"},
      {ContactStatus::InvalidSurface, "invalid_surface"}};
  for (const auto& [status, word] : words) {
    EXPECT_STREQ(toString(status), word);
    EXPECT_GT(std::string(describe(status)).size(), 5u);
  }
}

TEST(ContactSplit, CompiledClosedFormsMatchTheGeneralEllipsoidPath) {
  std::mt19937 gen(99);
  std::normal_distribution<double> n01;
  auto unit = [&] { return Vector3d(n01(gen), n01(gen), n01(gen)).normalized(); };
  for (int trial = 0; trial < 200; ++trial) {
    const Matrix3d R = Eigen::AngleAxisd(3.0 * n01(gen), unit()).toRotationMatrix();
    const Vector3d p = 0.01 * unit();
    const SensorWrench w{-3.0 * unit() + Vector3d(0, 0, -3), 0.02 * Vector3d(n01(gen), n01(gen), n01(gen))};
    // An ellipsoid given by a general A (not symmetric), placed by (R, p).
    Ellipsoid e;
    e.A = Matrix3d::Identity() + 0.3 * Matrix3d::Random();
    e.R = 0.02;
    const Surface placed{e, p, R};
    const ContactResult compiled = contact(ContactSurface(placed), w);
    ContactResult general = contactEllipsoid(e, toSurfaceFrame(placed.pose(), w), {});
    ASSERT_EQ(compiled.status, general.status) << trial;
    if (!compiled.contact()) continue;
    EXPECT_LT((compiled.point_m - (R * general.point_m + p)).norm(), 1e-12) << trial;
    EXPECT_LT((compiled.normal - R * general.normal).norm(), 1e-10) << trial;
    EXPECT_NEAR(compiled.normal_torque_Nm, general.normal_torque_Nm, 1e-12);
    // A sphere is the ellipsoid A = I / r, R = 1.
    Ellipsoid asSphere;
    asSphere.A = Matrix3d::Identity() / 0.02;
    asSphere.R = 1.0;
    const ContactResult sphere = contact(Surface{Sphere{0.02}, p, R}, w);
    general = contactEllipsoid(asSphere, toSurfaceFrame(placed.pose(), w), {});
    ASSERT_EQ(sphere.status, general.status);
    if (sphere.contact()) {
      EXPECT_LT((sphere.point_m - (R * general.point_m + p)).norm(), 1e-12);
    }
  }
}

TEST(ContactSplit, EllipsoidFromSemiAxesAndRotation) {
  const Matrix3d axes = Eigen::AngleAxisd(0.8, Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  const Vector3d semi(0.01, 0.02, 0.03);
  const Ellipsoid e = Ellipsoid::fromSemiAxes(semi, axes);
  for (int i = 0; i < 3; ++i) {
    // The end of each semi-axis lies on the surface with its normal along that axis.
    Vector3d g;
    EXPECT_NEAR(surfaceFunction(e, semi[i] * axes.col(i), &g), 0.0, 1e-14);
    EXPECT_LT((g.normalized() - axes.col(i)).norm(), 1e-12);
  }
  Vector3d a;
  Matrix3d V;
  ellipsoidAxes(e, a, V);
  EXPECT_NEAR(a.maxCoeff(), 0.03, 1e-15);
  EXPECT_NEAR(a.minCoeff(), 0.01, 1e-15);
  // The same ellipsoid as a general (A, R) gives the same contact.
  Ellipsoid scaled;
  scaled.A = 0.05 * e.A;
  scaled.R = 0.05;
  const SensorWrench w{Vector3d(0.2, 0.1, -2), Vector3d(0.01, -0.004, 0.0005)};
  const ContactResult x = contact(Surface{e}, w), y = contact(Surface{scaled}, w);
  ASSERT_TRUE(x.contact() && y.contact());
  EXPECT_LT((x.point_m - y.point_m).norm(), 1e-14);
}

TEST(ContactSplit, PureForcesAreSolvedOnEveryShape) {
  // No torsional moment (f . m = 0): the contact is where the wrench axis enters the surface.
  const Surface shapes[] = {Surface::sphere(0.02), Surface::ellipsoid(Vector3d(0.015, 0.02, 0.025)),
                            Surface::cylinder(0.01, Vector3d::UnitX()), Surface::plane(Vector3d::UnitZ(), 0.01),
                            Surface::superquadric(Vector3d(0.015, 0.015, 0.02), 0.6, 0.9)};
  for (const Surface& s : shapes) {
    // The entry of the vertical line x = 3 mm, y = 1 mm from above, by bisection on S.
    const Vector3d xy(0.003, 0.001, 0.0);
    double lo = 0.0, hi = 0.05;
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi);
      (surfaceFunction(s.shape, xy + mid * Vector3d::UnitZ(), nullptr) < 0.0 ? lo : hi) = mid;
    }
    const Vector3d c = xy + 0.5 * (lo + hi) * Vector3d::UnitZ();
    const Vector3d f(0, 0, -4.0);
    const ContactResult r = contact(s, SensorWrench{f, c.cross(f)});
    ASSERT_TRUE(r.contact()) << shapeName(s.shape) << ": " << describe(r.status);
    EXPECT_LT((r.point_m - c).norm(), 1e-12) << shapeName(s.shape);
    EXPECT_NEAR(r.normal_torque_Nm, 0.0, 1e-14) << shapeName(s.shape);
    EXPECT_EQ(r.torsion_Nm, std::abs(r.normal_torque_Nm));
  }
}

TEST(ContactSplit, SuperquadricNewtonFromTheEnclosingEllipsoid) {
  // The enclosing ellipsoid holds the superquadric: S <= 0 at its extreme points.
  for (double e1 : {0.3, 0.7, 1.0, 1.4}) {
    for (double e2 : {0.3, 0.8, 1.0, 1.6}) {
      const Superquadric q{Vector3d(0.01, 0.015, 0.02), e1, e2};
      const ContactSurface cs{Surface{q}};
      const double s = cs.constants().enclosing_scale;
      EXPECT_GE(s, 1.0);
      for (int k = 0; k < 500; ++k) {  // points of the superquadric lie inside the scaled ellipsoid
        const double eta = -1.5 + 3.0 * k / 499.0, omega = 0.37 * k;
        auto spow = [](double v, double e) { return (v < 0 ? -1.0 : 1.0) * std::pow(std::abs(v), e); };
        const Vector3d c(spow(std::cos(eta), e1) * spow(std::cos(omega), e2),
                         spow(std::cos(eta), e1) * spow(std::sin(omega), e2), spow(std::sin(eta), e1));
        EXPECT_LE(c.norm(), s * (1.0 + 1e-9)) << e1 << " " << e2;
      }
    }
  }
  // Newton converges in few iterations where the closed form of the enclosing ellipsoid starts it.
  const Surface s = Surface::superquadric(Vector3d(0.012, 0.01, 0.018), 0.7, 0.8);
  const Vector3d c(0.0, 0.0, 0.018), f(0.3, 0.2, -3.0);
  const ContactResult r = contact(s, SensorWrench{f, c.cross(f) + 1e-4 * Vector3d::UnitZ()});
  ASSERT_TRUE(r.contact());
  EXPECT_LT((r.point_m - c).norm(), 1e-12);
  EXPECT_LE(r.iterations, 12);
}
