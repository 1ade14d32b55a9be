// FYD: characterization, Initialization against table 4.1, crown drive with and without the
// deadband, and the VR cones (4.2)-(4.6).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bioaware/softness/fyd.hpp"
#include "test_util.hpp"

namespace bioaware::softness {
namespace {

TEST(Fyd, InitializationRecoversTable41Positions) {
  const FydModel m = defaultFydModel();
  ASSERT_EQ(m.specimens.size(), 5u);
  EXPECT_EQ(m.specimens[2].name, "SS3");
  for (const auto& s : m.specimens) {
    EXPECT_NEAR(initializationCrown(m, s.stiffness_N_per_m), s.crown_m, 1e-3) << s.name;  // within 1 mm
  }
  test::expectInputError([&] { initializationCrown(m, -1.0); }, "stiffness_N_per_mm", "-0.001");
}

TEST(Fyd, StiffnessRangeIsTheCharacterizationAtTheTravelEnds) {
  const FydModel m = defaultFydModel();
  const Limits k = fydStiffnessRange(m);
  // models/softness/fyd.yaml: 0.0459 N/mm at 0 mm, 0.2034 N/mm at 30 mm.
  EXPECT_NEAR(k.lo, 45.9, 1e-9);
  EXPECT_NEAR(k.hi, 203.4, 1e-9);
  for (const auto& s : m.specimens) EXPECT_TRUE(k.contains(s.stiffness_N_per_m)) << s.name;
  EXPECT_FALSE(k.contains(500.0));  // the 0.5 N/mm a user asked for: beyond the crown
  EXPECT_NEAR(initializationCrown(m, k.hi), m.travel_hi_m, 1e-9);
}

TEST(Fyd, LinearCharacteristicsInterpolateBetweenPositions) {
  const FydModel m = defaultFydModel();
  // Midway between 5 and 10 mm the slope is the mean of the two characterized slopes.
  const double k = 0.5 * (m.stiffness.y[1] + m.stiffness.y[2]);
  EXPECT_NEAR(fydForceFromDepth(m, 7.5e-3, 4e-3), k * 4e-3, 1e-12);
  // F(A) of a spherical cap: A = 2 pi R delta gives the same force as F(delta).
  const double area = 2.0 * std::numbers::pi * m.indenter_radius_m * 4e-3;
  EXPECT_NEAR(fydForceFromArea(m, 7.5e-3, area), fydForceFromDepth(m, 7.5e-3, 4e-3), 1e-12);
}

struct CrownRun {
  int switches = 0;
  double final_error = 0.0;
  int final_s = 0;
};

CrownRun runCrown(const FydModel& m, bool deadband, double p_ref) {
  CrownController ctl(m, deadband);
  CrownState x;
  x.position_m = 2e-3;
  std::mt19937_64 rng(7);
  const double dt = 1.0 / m.rate_hz;
  CrownRun out;
  int last = 0;
  for (int k = 0; k < 10000; ++k) {
    const int s = ctl.step(p_ref, potentiometer(m, x.position_m, rng));
    if (k > 8000 && s != last) ++out.switches;  // the last 2 s: should be at rest
    last = s;
    crownStep(m, x, s, dt);
    out.final_s = s;
  }
  out.final_error = x.position_m - p_ref;
  return out;
}

TEST(Fyd, CrownReachesTheReferenceAndTheDeadbandStopsTheChatter) {
  const FydModel m = defaultFydModel();
  const double p_ref = initializationCrown(m, m.specimens[3].stiffness_N_per_m);
  const CrownRun plain = runCrown(m, false, p_ref);
  const CrownRun band = runCrown(m, true, p_ref);
  EXPECT_GT(plain.switches, 100);  // the thesis comparator never rests with a noisy potentiometer
  EXPECT_EQ(band.switches, 0);
  EXPECT_EQ(band.final_s, 0);
  EXPECT_LT(std::abs(band.final_error), m.restart_m + 3 * m.pot_noise_m);
}

TEST(Fyd, ConeHeightByTheSimilarTriangles) {
  const double R = 30e-3, area = 100e-6, i = 5e-3;
  const IndentationCone c = indentationCone(R, area, i);
  EXPECT_NEAR(c.r_m, std::sqrt(area / std::numbers::pi), 1e-15);
  // (4.4): OC = r* i / (R - r*) and (4.5): h = i + OC, independently of (4.6).
  EXPECT_NEAR(c.h_m, i + c.r_m * i / (R - c.r_m), 1e-15);
  // The cone's radius at depth i is the contact radius.
  EXPECT_NEAR(R * (1.0 - i / c.h_m), c.r_m, 1e-15);
  test::expectInputError([] { indentationCone(10e-3, 1e-3, 1e-3); }, "contact_area", "not smaller");
}

TEST(Fyd, MeshHasTheContactDiscAndTheLateralSurface) {
  const IndentationCone c = indentationCone(30e-3, 150e-6, 6e-3);
  const int seg = 256, rings = 4;
  const Mesh mesh = indentationMesh(c, seg, rings);
  EXPECT_EQ(mesh.vertices.size(), std::size_t((rings + 1) * seg + 1));
  EXPECT_EQ(mesh.triangles.size(), std::size_t(2 * rings * seg + seg));
  double lateral = 0.0, disc = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& a = mesh.vertices[mesh.triangles[t][0]];
    const auto& b = mesh.vertices[mesh.triangles[t][1]];
    const auto& d = mesh.vertices[mesh.triangles[t][2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2], cz = u[0] * v[1] - u[1] * v[0];
    const double area = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    (t < std::size_t(2 * rings * seg) ? lateral : disc) += area;
  }
  EXPECT_NEAR(disc, 150e-6, 1e-3 * 150e-6);
  const double slant = std::hypot(c.R_m - c.r_m, c.i_m);
  EXPECT_NEAR(lateral, std::numbers::pi * (c.R_m + c.r_m) * slant, 1e-3 * lateral);
  const auto cones = nestedCones(30e-3, {50e-6, 100e-6}, {2e-3, 4e-3});
  ASSERT_EQ(cones.size(), 2u);
  EXPECT_GT(cones[1].h_m, cones[0].h_m);
}

}  // namespace
}  // namespace bioaware::softness
