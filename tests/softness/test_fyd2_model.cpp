// FYD-2 model: (5.1), (5.3), the contact angle in closed form vs the tangent formula (5.11),
// the printed (5.11), the tables, and model loading errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "bioaware/softness/fyd2_model.hpp"
#include "test_util.hpp"

namespace bioaware::softness {
namespace {

constexpr double Rf = 7e-3, l = 20e-3;

TEST(Fyd2Model, QuadraticForceAndLinearStiffness) {
  const double lambda = 0.1e6;  // 0.1 N/mm^2
  const double delta = indentationFromForce(2.5, lambda);  // (5.3)
  EXPECT_NEAR(delta, 5e-3, 1e-12);
  // (5.1): sigma = dF/d delta, compared with a central difference of F = lambda delta^2.
  const double h = 1e-7;
  const double fd = (lambda * (delta + h) * (delta + h) - lambda * (delta - h) * (delta - h)) / (2 * h);
  EXPECT_NEAR(stiffnessAt(lambda, delta), fd, 1e-6 * fd);
  EXPECT_EQ(indentationFromForce(-1.0, lambda), 0.0);
}

TEST(Fyd2Model, ContactAngleSatisfiesTheTangencyCondition) {
  for (double d : {1e-3, 4e-3, 9e-3, 13e-3, 16e-3, 25e-3}) {
    const double phi = contactAngle(d, Rf, l);
    // Tangent point A = (R_f sin phi, db + R_f cos phi) (y down); HA must be perpendicular to OA.
    const double db = d - Rf;
    const double ax = Rf * std::sin(phi), ay = db + Rf * std::cos(phi);
    const double hx = l, hy = 0.0;
    const double dot = (ax - 0.0) * (hx - ax) + (ay - db) * (hy - ay);
    EXPECT_NEAR(dot, 0.0, 1e-12) << "delta " << d;
    // (5.10): sin(phi) = HB / HA with (5.8), (5.9).
    const double HA = std::sqrt(l * l + db * db - Rf * Rf);
    EXPECT_NEAR(std::sin(phi), (db + Rf * std::cos(phi)) / HA, 1e-12);
  }
  EXPECT_NEAR(contactAngle(1e-9, Rf, l), 0.0, 1e-6);
  EXPECT_NEAR(contactAngle(1.0, Rf, l), std::numbers::pi / 2, 0.03);  // wraps the hemisphere when deep
}

TEST(Fyd2Model, CorrectedTangentFormulaMatchesClosedFormAndPrintedOneDoesNot) {
  for (double d : {2e-3, 6e-3, 10e-3, 12e-3}) {  // away from the singular delta = 2 R_f
    EXPECT_NEAR(contactAngleTangentFormula(d, Rf, l), contactAngle(d, Rf, l), 1e-12) << d;
    EXPECT_GT(std::abs(contactAngleAsPrinted(d, Rf, l) - contactAngle(d, Rf, l)), 0.1) << d;
  }
}

TEST(Fyd2Model, AreaGrowsWithIndentationUpToTheFingertipDisc) {
  double prev = 0.0;
  for (double d = 1e-3; d < 30e-3; d += 1e-3) {
    const double a = modelContactArea(d, Rf, l);
    EXPECT_GT(a, prev);
    prev = a;
  }
  EXPECT_LT(prev, std::numbers::pi * Rf * Rf);
  EXPECT_NEAR(fabricAngle(20e-3, l), std::numbers::pi / 4, 1e-12);  // (5.4)
}

TEST(Fyd2Model, TablesInterpolateAndInvert) {
  MonotoneTable t{{0.0, 1.0, 3.0}, {1.0, 3.0, 4.0}};
  EXPECT_DOUBLE_EQ(t.at(0.5), 2.0);
  EXPECT_DOUBLE_EQ(t.at(2.0), 3.5);
  EXPECT_DOUBLE_EQ(t.inverse(3.5), 2.0);
  EXPECT_DOUBLE_EQ(t.inverse(100.0), 3.0);
  EXPECT_DOUBLE_EQ(t.slope(2.5), 0.5);
}

TEST(Fyd2Model, DefaultModelLoadsInSI) {
  const Fyd2Model m = defaultFyd2Model();
  EXPECT_NEAR(m.finger_radius_m, 7e-3, 1e-15);
  EXPECT_NEAR(m.sigma_ref_N_per_m, 1000.0, 1e-9);  // 1 N/mm
  EXPECT_NEAR(m.lambda.at(m.lambda.x.front()), 0.005e6, 1e-6);
  EXPECT_NEAR(m.load_cell_range_N, 7.65, 1e-12);
}

TEST(Fyd2Model, BadFileNamesTheField) {
  const std::string src = std::string(BIOAWARE_SOURCE_DIR) + "/models/softness/fyd2.yaml";
  std::ifstream in(src);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find("finger_radius_mm: 7.0");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 21, "finger_radius_mm: -3");
  const auto path = std::filesystem::temp_directory_path() / "bioaware_fyd2_bad.yaml";
  std::ofstream(path) << text;
  test::expectInputError([&] { loadFyd2Model(path.string()); }, "contact.finger_radius_mm", "-3");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace bioaware::softness
