// Soft pads: each law's inverse against the law itself, and contacts solved on the indented
// surface against closed forms (a sphere under a Hooke pad is the sphere of radius r - f_n/k).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "bioaware/ftsense/contact.hpp"
#include "test_util.hpp"

using namespace bioaware::ftsense;
using Eigen::Vector3d;

namespace {

Pad hooke(double thickness_m, double k) {
  Pad p;
  p.model = PadModel::Hooke;
  p.thickness_m = thickness_m;
  p.stiffness_N_per_m = k;
  return p;
}

Pad quadratic(double thickness_m, double k, double k2) {
  Pad p = hooke(thickness_m, k);
  p.model = PadModel::Quadratic;
  p.stiffness_N_per_m2 = k2;
  return p;
}

Pad power(double thickness_m, double F_t, double exponent) {
  Pad p;
  p.model = PadModel::Power;
  p.thickness_m = thickness_m;
  p.force_at_thickness_N = F_t;
  p.exponent = exponent;
  return p;
}

/// The law itself, f_n(d): what padIndentation inverts.
double law(const Pad& p, double d) {
  switch (p.model) {
    case PadModel::Hooke: return p.stiffness_N_per_m * d;
    case PadModel::Quadratic: return p.stiffness_N_per_m * d + p.stiffness_N_per_m2 * d * d;
    case PadModel::Power: return p.force_at_thickness_N * std::pow(d / p.thickness_m, p.exponent);
    case PadModel::None: return 0.0;
  }
  return 0.0;
}

Vector3d tangentTo(const Vector3d& n, const Vector3d& hint) { return (hint - hint.dot(n) * n).normalized(); }

}  // namespace

TEST(Pad, IndentationInvertsEachLaw) {
  for (const Pad& p : {hooke(0.003, 2000.0), quadratic(0.003, 1500.0, 4e5), quadratic(0.003, 1500.0, 0.0),
                       power(0.004, 30.0, 1.5), power(0.004, 30.0, 0.7)}) {
    for (double d : {1e-6, 2e-4, 1e-3, 0.0025}) {
      EXPECT_NEAR(padIndentation(p, law(p, d)), d, 1e-15) << toString(p.model) << " d = " << d;
    }
    EXPECT_EQ(padIndentation(p, 0.0), 0.0);
    EXPECT_EQ(padIndentation(p, -1.0), 0.0);                 // pulling: no indentation
    EXPECT_EQ(padIndentation(p, 1e9), p.thickness_m);        // squeezed through: bottomed out
    EXPECT_EQ(padIndentation(p, std::nan("")), 0.0);
  }
  EXPECT_EQ(padIndentation(Pad{}, 5.0), 0.0);
  EXPECT_STREQ(toString(PadModel::Quadratic), "quadratic");
  EXPECT_EQ(parsePadModel("power", "pad.model"), PadModel::Power);
  bioaware::test::expectInputError([] { parsePadModel("gel", "pad.model"); }, "pad.model", "'gel'");
  bioaware::test::expectInputError([] { checkPad(hooke(0.0, 10.0), "pad"); }, "pad.thickness_m", "> 0");
  bioaware::test::expectInputError([] { checkPad(quadratic(0.001, 10.0, -1.0), "pad"); }, "pad.stiffness_N_per_m2",
                                   ">= 0");
}

TEST(Pad, SphereUnderHookePadIsTheSphereOfRadiusRMinusFnOverK) {
  std::mt19937 gen(7);
  std::normal_distribution<double> n01;
  const double r = 0.02, k = 2500.0;
  Surface soft = Surface::sphere(r, Vector3d(0.003, -0.002, 0.01));
  soft.pad = hooke(0.004, k);
  const ContactSurface compiled(soft);
  ASSERT_TRUE(compiled.valid());
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d n = Vector3d(n01(gen), n01(gen), n01(gen)).normalized();
    const double fn = 0.5 + 4.0 * (trial % 10) / 10.0;  // up to 4.5 N: d = f_n / k up to 1.8 mm
    const Vector3d f = -fn * n + 0.4 * fn * tangentTo(n, Vector3d(n01(gen), n01(gen), n01(gen)));
    const double K = 1e-3 * n01(gen);
    // The contact on the closed-form indented sphere, radius r - f_n / k.
    const Surface shrunk = Surface::sphere(r - fn / k, soft.center_m);
    const Vector3d c = soft.center_m + (r - fn / k) * n;
    const ContactResult res = contact(compiled, wrenchFromContact(shrunk, c, f, K));
    ASSERT_TRUE(res.contact()) << describe(res.status);
    EXPECT_LT((res.point_m - c).norm(), 1e-12);
    EXPECT_NEAR(res.indentation_m, fn / k, 1e-14);
    EXPECT_NEAR(res.normal_force_N, fn, 1e-11);
    EXPECT_NEAR(res.normal_torque_Nm, K, 1e-12);
    EXPECT_LT((res.normal - n).norm(), 1e-10);
    EXPECT_GT(res.iterations, 0);  // fixed-point steps
    // The iterative solver on the same pad agrees.
    const ContactResult it = contactByIteration(soft, wrenchFromContact(shrunk, c, f, K));
    ASSERT_TRUE(it.contact());
    EXPECT_LT((it.point_m - c).norm(), 1e-9);
    EXPECT_NEAR(it.indentation_m, fn / k, 1e-11);
  }
}

TEST(Pad, PlaneCylinderAndEllipsoidUnderEachLaw) {
  // Plane z = 10 mm under a quadratic pad: the contact lies on z = 10 mm - d(f_n), f_n = -f_z.
  Surface plane = Surface::plane(Vector3d::UnitZ(), 0.010);
  plane.pad = quadratic(0.003, 1500.0, 4e5);
  const Vector3d f(0.4, -0.3, -3.0);
  const double d = (-1500.0 + std::sqrt(1500.0 * 1500.0 + 4 * 4e5 * 3.0)) / (2 * 4e5);  // k2 d^2 + k d = 3
  const Vector3d c(0.004, 0.002, 0.010 - d);
  const ContactResult rp = contact(plane, SensorWrench{f, c.cross(f) + 2e-4 * Vector3d::UnitZ()});
  ASSERT_TRUE(rp.contact());
  EXPECT_LT((rp.point_m - c).norm(), 1e-13);
  EXPECT_NEAR(rp.indentation_m, d, 1e-15);
  EXPECT_NEAR(rp.normal_torque_Nm, 2e-4, 1e-15);

  // A cylinder of radius 8 mm along x under a power-law pad: radius 8 mm - t (f_n / F_t)^(1/p).
  Surface cyl = Surface::cylinder(0.008, Vector3d::UnitX());
  cyl.pad = power(0.003, 25.0, 1.5);
  const double fn = 2.0, dc = 0.003 * std::pow(fn / 25.0, 1.0 / 1.5);
  const Vector3d nc = Vector3d(0, std::sin(0.7), std::cos(0.7));
  const Vector3d cc = Vector3d(0.012, 0, 0) + (0.008 - dc) * nc;
  const Vector3d fc = -fn * nc + 0.5 * Vector3d::UnitX();
  const ContactResult rc = contact(cyl, wrenchFromContact(Surface::cylinder(0.008 - dc, Vector3d::UnitX()), cc, fc, -1e-4));
  ASSERT_TRUE(rc.contact());
  EXPECT_LT((rc.point_m - cc).norm(), 1e-12);
  EXPECT_NEAR(rc.indentation_m, dc, 1e-14);
  EXPECT_NEAR(rc.tangential_force_N, 0.5, 1e-12);

  // A rotated ellipsoid under a Hooke pad: each semi-axis less d (the peer's model), checked by
  // building the contact on that shrunk ellipsoid and by the iterative solver.
  const Eigen::Matrix3d axes = Eigen::AngleAxisd(0.6, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Vector3d semi(0.010, 0.012, 0.020);
  Surface ell = Surface::ellipsoid(semi, axes);
  ell.center_m = Vector3d(0.001, 0.0, -0.002);
  ell.pad = hooke(0.003, 3000.0);
  const double fe = 3.6, de = fe / 3000.0;
  Surface shrunk = Surface::ellipsoid(semi.array() - de, axes);
  shrunk.center_m = ell.center_m;
  const Vector3d u = Vector3d(0.3, -0.5, 0.8).normalized();
  const Vector3d ce = ell.center_m + axes * (semi.array() - de).matrix().cwiseProduct(u);
  const Vector3d ne = surfaceNormal(shrunk, ce);
  const Vector3d fE = -fe * ne + 1.0 * tangentTo(ne, Vector3d::UnitX());
  const SensorWrench we = wrenchFromContact(shrunk, ce, fE, 5e-4);
  const ContactResult re = contact(ell, we);
  ASSERT_TRUE(re.contact()) << describe(re.status);
  EXPECT_LT((re.point_m - ce).norm(), 1e-12);
  EXPECT_NEAR(re.indentation_m, de, 1e-14);
  EXPECT_NEAR(re.normal_force_N, fe, 1e-11);
  const ContactResult ie = contactByIteration(ell, we);
  ASSERT_TRUE(ie.contact());
  EXPECT_LT((ie.point_m - ce).norm(), 1e-9);
}

TEST(Pad, SuperquadricAndBottomingOut) {
  const Superquadric q{Vector3d(0.012, 0.010, 0.018), 0.7, 0.8};
  Surface soft{q};
  soft.pad = hooke(0.002, 4000.0);
  const double fn = 3.0, d = fn / 4000.0;
  const Superquadric shrunkShape{q.semi_axes_m.array() - d, q.e1, q.e2};
  const Surface shrunk{shrunkShape};
  // A point of the shrunk superquadric by Barr's parametrisation (eta, omega) = (0.5, 0.4).
  auto spow = [](double v, double e) { return (v < 0 ? -1.0 : 1.0) * std::pow(std::abs(v), e); };
  const Vector3d& a = shrunkShape.semi_axes_m;
  const Vector3d c(a.x() * spow(std::cos(0.5), q.e1) * spow(std::cos(0.4), q.e2),
                   a.y() * spow(std::cos(0.5), q.e1) * spow(std::sin(0.4), q.e2), a.z() * spow(std::sin(0.5), q.e1));
  const Vector3d n = surfaceNormal(shrunk, c);
  const ContactResult r = contact(soft, wrenchFromContact(shrunk, c, -fn * n + 0.3 * tangentTo(n, Vector3d::UnitZ()), 0.0));
  ASSERT_TRUE(r.contact()) << describe(r.status);
  EXPECT_LT((r.point_m - c).norm(), 1e-10);
  EXPECT_NEAR(r.indentation_m, d, 1e-12);

  // A press beyond the pad: the indentation stops at the thickness, the contact on the core.
  Surface sphere = Surface::sphere(0.02);
  sphere.pad = hooke(0.002, 1000.0);  // 2 N squeezes it through
  const Vector3d f(0, 0, -5.0), cTop(0, 0, 0.018);
  const ContactResult b = contact(sphere, SensorWrench{f, cTop.cross(f)});
  ASSERT_TRUE(b.contact());
  EXPECT_EQ(b.indentation_m, 0.002);
  EXPECT_LT((b.point_m - cTop).norm(), 1e-14);
}

TEST(Pad, InconsistentPadsAreInvalidSurfaces) {
  Surface s = Surface::sphere(0.01);
  s.pad = hooke(0.02, 1000.0);  // thicker than the sphere
  EXPECT_FALSE(ContactSurface(s).valid());
  EXPECT_EQ(contact(s, SensorWrench{Vector3d(0, 0, -1), Vector3d::Zero()}).status, ContactStatus::InvalidSurface);
  bioaware::test::expectInputError([&] { checkSurface(s, "surface"); }, "surface.pad.thickness_m", "smaller");
  s.pad = power(0.002, 10.0, -1.0);
  EXPECT_FALSE(ContactSurface(s).valid());
  bioaware::test::expectInputError([&] { checkSurface(s, "surface"); }, "surface.pad.exponent", "> 0");
}
