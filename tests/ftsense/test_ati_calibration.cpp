// ATI .cal calibration files: our basic matrix and tool transform against ATI's own transformed
// rows (UserAxis) of two published files, the transform against physics, units, bad files.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>

#include "bioaware/core/error.hpp"
#include "bioaware/ftsense/ati_calibration.hpp"

using namespace bioaware;
using namespace bioaware::ftsense;

namespace {

std::string dataFile(const std::string& name) { return std::string(BIOAWARE_SOURCE_DIR) + "/tests/ftsense/data/" + name; }

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A minimal file: a diagonal matrix, the given units and transform.
std::string minimalCal(const std::string& force_units, const std::string& torque_units, const std::string& dist_units,
                       const std::string& transform, const std::string& extra_attributes = "") {
  std::string xml = "<FTSensor Serial=\"FT1\" NumGages=\"6\"><Calibration ForceUnits=\"" + force_units +
                    "\" TorqueUnits=\"" + torque_units + "\" DistUnits=\"" + dist_units + "\" " + extra_attributes + ">";
  const char* axes[6] = {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};
  for (int a = 0; a < 6; ++a) {
    xml += "<Axis Name=\"" + std::string(axes[a]) + "\" values=\"";
    for (int g = 0; g < 6; ++g) xml += (g == a ? std::to_string(a + 1) : std::string("0")) + " ";
    xml += "\" max=\"" + std::to_string(10 * (a + 1)) + "\" scale=\"2\"/>";
  }
  return xml + transform + "</Calibration></FTSensor>";
}

/// `text` with its first `from` replaced by `to`.
std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.substr(0, at) + to + text.substr(at + from.size());
}

std::string expectInputError(const std::string& xml) {
  try {
    parseAtiCalibration(xml, "t.cal");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << xml;
  return "";
}

}  // namespace

// ATI's files hold the basic matrix (Axis rows and their scale) and, in newer files, the matrix
// with the built-in tool transform applied (UserAxis), both rounded to 5 decimals. Our working
// matrix from the first must give the second: ATI's computation against ours.
TEST(AtiCalibration, WorkingMatrixReproducesAtisUserAxisRows) {
  struct Case {
    const char* file;
    double torque_to_si;  // the file's torque unit in N m
  } cases[] = {{"ati_gamma_FT8578.cal", 1.0}, {"ati_nano17_FT8577.cal", 1e-3}};
  for (const auto& c : cases) {
    const AtiCalibration cal = loadAtiCalibration(dataFile(c.file));
    ASSERT_EQ(cal.gauges, 6);
    ASSERT_EQ(cal.user_axis.cols(), 6) << c.file;
    for (int a = 0; a < 6; ++a)
      for (int g = 0; g < 6; ++g) {
        // 1.5e-5 in the file's units: the two rows' rounding (5e-6 each, plus the Axis rows'
        // through the displacement).
        const double tol = 1.5e-5 * (a < 3 ? 1.0 : c.torque_to_si);
        EXPECT_NEAR(cal.matrix(a, g), cal.user_axis(a, g), tol) << c.file << " axis " << a << " gauge " << g;
      }
  }
}

TEST(AtiCalibration, ReadsHeaderUnitsAndSiFactors) {
  const AtiCalibration cal = loadAtiCalibration(dataFile("ati_nano17_FT8577.cal"));
  EXPECT_EQ(cal.serial, "FT8577");
  EXPECT_EQ(cal.body_style, "Nano17");
  EXPECT_EQ(cal.part_number, "SI-25-0.25");
  EXPECT_EQ(cal.cal_date, "3/5/2014");
  EXPECT_EQ(cal.force_units, "N");
  EXPECT_EQ(cal.torque_units, "N-mm");
  EXPECT_NEAR(cal.tool_transform[2], 6.096e-3, 1e-15);  // Dz = 6.096 mm
  EXPECT_NEAR(cal.max_load[2], 35.0, 1e-12);
  EXPECT_NEAR(cal.max_load[5], 0.250, 1e-12);           // 250 N mm
  EXPECT_NEAR(cal.basic(0, 3), 37.34247 / 11.3650042049178, 1e-12);
  EXPECT_NEAR(cal.basic(4, 0), -43.12768 / 1.82292883446332 * 1e-3, 1e-15);
  EXPECT_FALSE(cal.temperature_compensation);
}

// ATI ftconfig.c writes R element by element; ours is built from Eigen angle-axis rotations.
TEST(AtiCalibration, ToolTransformMatchesAtisElementFormula) {
  Vector6d t;
  t << 0.01, -0.02, 0.03, 0.3, -0.7, 1.1;
  const Eigen::Matrix<double, 6, 6> T = toolTransformMatrix(t);
  const double sx = std::sin(t[3]), cx = std::cos(t[3]), sy = std::sin(t[4]), cy = std::cos(t[4]);
  const double sz = std::sin(t[5]), cz = std::cos(t[5]);
  Eigen::Matrix3d R;
  R << cy * cz, sx * sy * cz + cx * sz, sx * sz - cx * sy * cz,  //
      -cy * sz, -sx * sy * sz + cx * cz, sx * cz + cx * sy * sz,  //
      sy, -sx * cy, cx * cy;
  const double dx = t[0], dy = t[1], dz = t[2];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(T(i, j), R(i, j), 1e-14);
      EXPECT_NEAR(T(3 + i, 3 + j), R(i, j), 1e-14);
      EXPECT_NEAR(T(i, 3 + j), 0.0, 1e-14);
    }
    EXPECT_NEAR(T(3 + i, 0), R(i, 2) * dy - R(i, 1) * dz, 1e-14);
    EXPECT_NEAR(T(3 + i, 1), R(i, 0) * dz - R(i, 2) * dx, 1e-14);
    EXPECT_NEAR(T(3 + i, 2), R(i, 1) * dx - R(i, 0) * dy, 1e-14);
  }
}

// Physics: a force f applied at point p (sensor frame) reads (f, p x f) at the sensor origin;
// about the tool origin d, in the tool frame, it is (R^T f, R^T (p - d) x f).
TEST(AtiCalibration, ToolTransformGivesTheWrenchAboutTheToolOrigin) {
  Vector6d t;
  t << 0.004, 0.0, 0.012, 0.0, 0.0, 0.5 * 3.14159265358979323846;
  const Eigen::Vector3d f(1.0, -2.0, 5.0), p(0.01, 0.02, 0.03);
  Vector6d w_S;
  w_S << f, p.cross(f);
  const Vector6d w_T = toolTransformMatrix(t) * w_S;
  const Eigen::Matrix3d R_ST = Eigen::AngleAxisd(t[5], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d d = t.head<3>();
  EXPECT_TRUE(w_T.head<3>().isApprox(R_ST.transpose() * f, 1e-14));
  EXPECT_TRUE(w_T.tail<3>().isApprox(R_ST.transpose() * (p - d).cross(f), 1e-14));
}

// ATI computes the working matrix in the file's units (the displacement in torque units per
// force unit); we convert first and compute in SI. Both must give the same SI matrix.
TEST(AtiCalibration, ImperialFileComputedInSiEqualsAtisFileUnits) {
  const double lbf = 4.4482216152605, inch = 0.0254, pi = 3.14159265358979323846;
  const std::string shift = "<BasicTransform Dx=\"0.5\" Dy=\"0\" Dz=\"1\" Rx=\"0\" Ry=\"0\" Rz=\"90\"/>";
  const AtiCalibration imp = parseAtiCalibration(minimalCal("lbf", "lbf-in", "in", shift), "imp.cal");
  Vector6d scale, t_file, diag;
  scale << lbf, lbf, lbf, lbf * inch, lbf * inch, lbf * inch;
  t_file << 0.5, 0.0, 1.0, 0.0, 0.0, 0.5 * pi;  // in inches: lbf-in per lbf
  diag << 0.5, 1.0, 1.5, 2.0, 2.5, 3.0;          // the rows over their scale, file units
  const Eigen::Matrix<double, 6, 6> expected =
      scale.asDiagonal() * toolTransformMatrix(t_file) * Eigen::Matrix<double, 6, 6>(diag.asDiagonal());
  EXPECT_TRUE(imp.matrix.isApprox(expected, 1e-12)) << imp.matrix << "\n\n" << expected;
  for (int a = 0; a < 6; ++a) {
    EXPECT_NEAR(imp.basic(a, a), scale[a] * diag[a], 1e-12);
    EXPECT_NEAR(imp.max_load[a], scale[a] * 10 * (a + 1), 1e-9);
  }
  EXPECT_NEAR(imp.tool_transform[0], 0.5 * inch, 1e-15);
  EXPECT_NEAR(imp.tool_transform[5], 0.5 * pi, 1e-15);
  const AtiCalibration rad = parseAtiCalibration(
      minimalCal("kN", "kN-m", "mm", "<BasicTransform Rx=\"0.25\"/>", "AngleUnits=\"rad\""), "rad.cal");
  EXPECT_NEAR(rad.tool_transform[3], 0.25, 1e-15);
  EXPECT_NEAR(rad.basic(0, 0), 500.0, 1e-12);
}

TEST(AtiCalibration, UserAxisOnlyFileIsTheWorkingMatrix) {
  std::string xml = readText(dataFile("ati_gamma_FT8578.cal"));
  // Drop the Axis rows: the UserAxis rows become the working matrix as they are.
  std::string stripped;
  std::istringstream in(xml);
  for (std::string line; std::getline(in, line);)
    if (line.find("<Axis ") == std::string::npos) stripped += line + "\n";
  const AtiCalibration full = parseAtiCalibration(xml, "full.cal");
  const AtiCalibration user = parseAtiCalibration(stripped, "user.cal");
  EXPECT_TRUE(user.matrix.isApprox(full.user_axis, 1e-15));
  EXPECT_TRUE(user.basic.isApprox(full.basic, 1e-4));  // through ATI's rounding of UserAxis
  EXPECT_NEAR(user.max_load[2], 400.0, 1e-12);
}

TEST(AtiCalibration, WrenchFromGaugesSubtractsTheBias) {
  const AtiCalibration cal = loadAtiCalibration(dataFile("ati_gamma_FT8578.cal"));
  Eigen::VectorXd v(6), bias(6);
  v << 0.1, -0.2, 0.3, 0.05, -0.4, 0.25;
  bias << 0.01, 0.02, -0.01, 0.0, 0.03, -0.02;
  const Vector6d w = wrenchFromGauges(cal, v, bias);
  for (int a = 0; a < 6; ++a) {
    double expected = 0.0;
    for (int g = 0; g < 6; ++g) expected += cal.matrix(a, g) * (v[g] - bias[g]);
    EXPECT_NEAR(w[a], expected, 1e-12);
  }
  EXPECT_TRUE(wrenchFromGauges(cal, bias, bias).isZero(0.0));
}

TEST(AtiCalibration, GaugeCsvColumnsAndErrors) {
  const Eigen::MatrixXd v = parseGaugeVoltages("t_s,g1_V,g2_V,g3_V,g4_V,g5_V,g6_V\n0,1,2,3,4,5,6\n1,6,5,4,3,2,1\n", "g.csv", 6);
  ASSERT_EQ(v.rows(), 2);
  EXPECT_EQ(v(1, 0), 6.0);
  EXPECT_EQ(gaugeVoltageColumns(6).back(), "g6_V");
  try {
    parseGaugeVoltages("g1_V,g2_V,g3_V,g4_V,g5_V\n1,2,3,4,5\n", "g.csv", 6);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("g6_V"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseGaugeVoltages("g1_V,g2_V,g3_V,g4_V,g5_V,g6_V\n1,2,x,4,5,6\n", "g.csv", 6), InputError);
  EXPECT_THROW(parseGaugeVoltages("g1_V,g2_V,g3_V,g4_V,g5_V,g6_V\n", "g.csv", 6), InputError);
}

TEST(AtiCalibration, BadFilesNameTheElementAndValue) {
  const std::string ok = minimalCal("N", "N-m", "m", "");
  EXPECT_NO_THROW(parseAtiCalibration(ok, "t.cal"));
  std::string m = expectInputError("not xml <");
  EXPECT_NE(m.find("t.cal"), std::string::npos) << m;
  m = expectInputError("<Calibration/>");
  EXPECT_NE(m.find("FTSensor"), std::string::npos) << m;
  m = expectInputError(minimalCal("stone", "N-m", "m", ""));
  EXPECT_NE(m.find("ForceUnits"), std::string::npos) << m;
  EXPECT_NE(m.find("'stone'"), std::string::npos) << m;
  m = expectInputError(minimalCal("N", "N-m", "furlong", ""));
  EXPECT_NE(m.find("DistUnits"), std::string::npos) << m;
  m = expectInputError(minimalCal("N", "N-m", "m", "<BasicTransform Dz=\"nan\"/>"));
  EXPECT_NE(m.find("BasicTransform[@Dz]"), std::string::npos) << m;
  m = expectInputError(replaced(ok, "values=\"1 0 0 0 0 0 \"", "values=\"1 0 0 0 0\""));
  EXPECT_NE(m.find("Axis[1][@values]"), std::string::npos) << m;
  EXPECT_NE(m.find("got 5"), std::string::npos) << m;
  m = expectInputError(replaced(ok, "Name=\"Tz\"", "Name=\"Fx\""));
  EXPECT_NE(m.find("twice"), std::string::npos) << m;
  m = expectInputError(replaced(ok, "scale=\"2\"", "scale=\"0\""));
  EXPECT_NE(m.find("scale"), std::string::npos) << m;
  m = expectInputError("<FTSensor NumGages=\"6\"><Calibration ForceUnits=\"N\" TorqueUnits=\"N-m\"/></FTSensor>");
  EXPECT_NE(m.find("no calibration rows"), std::string::npos) << m;
  // Finite in the file, infinite in N.
  m = expectInputError(replaced(minimalCal("kN", "N-m", "m", ""), "values=\"1 0 0 0 0 0 \"", "values=\"9e307 0 0 0 0 0\""));
  EXPECT_NE(m.find("range of a double"), std::string::npos) << m;
  EXPECT_THROW(loadAtiCalibration(dataFile("no_such_file.cal")), InputError);
}
