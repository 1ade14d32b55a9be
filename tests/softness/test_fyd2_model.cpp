// FYD-2 model: (5.1), (5.3), the contact angle in closed form vs the tangent formula (5.11),
// the printed (5.11), the tables, and model loading errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "bioaware/softness/fyd2_model.hpp"
#include "bioaware/softness/model_text.hpp"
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

TEST(Fyd2Model, AreaCorrectionByThetaIsTable51Interpolated) {
  // Table 5.1 (ch. 5.3.1), C.F. per motor position, typed here from the thesis, not the file.
  const double theta_deg[8] = {10, 20, 30, 40, 50, 60, 70, 80};
  const double cf[8] = {1.5, 2, 1.5, 2.6, 3.2, 5, 6, 4.8};
  Fyd2Model m = defaultFyd2Model();
  ASSERT_EQ(m.area_correction_by_theta.x.size(), 8u);
  // The constant is the mean of the column.
  double mean = 0.0;
  for (double c : cf) mean += c / 8.0;
  EXPECT_NEAR(m.area_correction, mean, 1e-12);
  // The default plant keeps the constant at every angle.
  EXPECT_EQ(m.area_correction_source, AreaCorrectionSource::Constant);
  constexpr double kDeg = std::numbers::pi / 180.0;
  for (double th : {10.0, 45.0, 80.0}) EXPECT_DOUBLE_EQ(areaCorrectionAt(m, th * kDeg), m.area_correction);
  m.area_correction_source = AreaCorrectionSource::ByTheta;
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(areaCorrectionAt(m, theta_deg[i] * kDeg), cf[i], 1e-12) << theta_deg[i];
  // Between two angles the straight line through their C.F.s, e.g. 3/4 of the way 60 -> 70 deg.
  for (int i = 0; i < 7; ++i) {
    const double th = theta_deg[i] + 7.5;
    EXPECT_NEAR(areaCorrectionAt(m, th * kDeg), cf[i] + 0.75 * (cf[i + 1] - cf[i]), 1e-12) << th;
  }
  // Held at the ends of the characterized range, not extrapolated.
  EXPECT_NEAR(areaCorrectionAt(m, 5 * kDeg), 1.5, 1e-12);
  EXPECT_NEAR(areaCorrectionAt(m, 90 * kDeg), 4.8, 1e-12);
  ClampedTable t{{0.0, 1.0, 2.0}, {1.0, 3.0, 2.0}};  // not monotone: allowed
  EXPECT_DOUBLE_EQ(t.at(1.5), 2.5);
  EXPECT_DOUBLE_EQ(t.at(-1.0), 1.0);
  EXPECT_DOUBLE_EQ(t.at(7.0), 2.0);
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

TEST(Fyd2Model, ARegimeChoosesThePlantsAreaCorrection) {
  const std::string src = std::string(BIOAWARE_SOURCE_DIR) + "/models/softness/fyd2.yaml";
  std::ifstream in(src);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "    camera_latency_s: 0.033";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  auto withWord = [&](const std::string& word) {
    std::string t = text;
    t.insert(t.find('\n', at) + 1, "    area_correction: " + word + "\n");
    return t;
  };
  const Fyd2Model m = parseFyd2Model(withWord("by_theta"), "fyd2.yaml");
  const Fyd2Regime& r = findRegime(m, "thesis");
  EXPECT_EQ(r.area_correction_source, AreaCorrectionSource::ByTheta);
  EXPECT_EQ(findRegime(m, "hard").area_correction_source, AreaCorrectionSource::Constant);
  for (bool stiff : {true, false}) EXPECT_EQ(inRegime(m, r, stiff).area_correction_source, AreaCorrectionSource::ByTheta);
  EXPECT_EQ(m.area_correction_source, AreaCorrectionSource::Constant);  // the device's default is untouched
  test::expectInputError([&] { parseFyd2Model(withWord("sometimes"), "fyd2.yaml"); }, "regimes.thesis.area_correction", "sometimes");
  // by_theta without the table in the contact block.
  std::string no_table = withWord("by_theta");
  const auto tb = no_table.find("  area_correction_by_theta:");
  ASSERT_NE(tb, std::string::npos);
  no_table.erase(tb, no_table.find("\n", no_table.find("factor:", tb)) + 1 - tb);
  test::expectInputError([&] { parseFyd2Model(no_table, "fyd2.yaml"); }, "regimes.thesis.area_correction", "contact.area_correction_by_theta");
}

}  // namespace
}  // namespace bioaware::softness
