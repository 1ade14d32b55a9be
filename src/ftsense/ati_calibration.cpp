// ATI .cal files: the XML read with tinyxml2, every attribute checked and converted to SI, the
// working matrix built as ATI's DAQ F/T library builds it (basic matrix, then tool transform).
#include "bioaware/ftsense/ati_calibration.hpp"

#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"

namespace bioaware::ftsense {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLbf_N = 4.4482216152605;   // 1 lbf (exact: 0.45359237 kg x 9.80665 m/s^2)
constexpr double kInch_m = 0.0254;
constexpr double kGravity = 9.80665;         // kgf and gf: standard gravity
const char* kAtiAxes[6] = {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};

/// SI factor of a unit name, from the unit sets ATI's ftconfig.c accepts.
double unitFactor(const std::string& unit, const std::map<std::string, double>& known, const std::string& field) {
  const auto it = known.find(unit);
  if (it == known.end()) {
    std::string names;
    for (const auto& [name, f] : known) names += (names.empty() ? "" : ", ") + name;
    throw InputError(field, "unknown unit " + showValue(unit) + " (known: " + names + ")");
  }
  return it->second;
}

const std::map<std::string, double>& forceUnits() {
  static const std::map<std::string, double> m = {{"lb", kLbf_N}, {"lbf", kLbf_N}, {"klb", 1e3 * kLbf_N},
                                                  {"klbf", 1e3 * kLbf_N}, {"N", 1.0}, {"kN", 1e3},
                                                  {"kg", kGravity}, {"g", 1e-3 * kGravity}};
  return m;
}
const std::map<std::string, double>& torqueUnits() {
  static const double inlb = kLbf_N * kInch_m, ftlb = 12.0 * kLbf_N * kInch_m;
  static const std::map<std::string, double> m = {
      {"in-lb", inlb}, {"in-lbf", inlb}, {"lb-in", inlb}, {"lbf-in", inlb}, {"ft-lb", ftlb}, {"lb-ft", ftlb},
      {"ft-lbf", ftlb}, {"lbf-ft", ftlb}, {"N-m", 1.0}, {"Nm", 1.0}, {"N-mm", 1e-3}, {"Nmm", 1e-3},
      {"kg-cm", 1e-2 * kGravity}, {"kgcm", 1e-2 * kGravity}, {"kN-m", 1e3}, {"kNm", 1e3}};
  return m;
}
const std::map<std::string, double>& distUnits() {
  static const std::map<std::string, double> m = {{"in", kInch_m}, {"m", 1.0}, {"cm", 1e-2}, {"mm", 1e-3},
                                                  {"ft", 12.0 * kInch_m}};
  return m;
}
const std::map<std::string, double>& angleUnits() {
  static const std::map<std::string, double> m = {{"deg", kPi / 180.0}, {"degree", kPi / 180.0},
                                                  {"degrees", kPi / 180.0}, {"rad", 1.0},
                                                  {"radian", 1.0}, {"radians", 1.0}};
  return m;
}

std::string attribute(const tinyxml2::XMLElement* e, const char* name, const std::string& where, bool required,
                      const std::string& fallback = "") {
  const char* v = e->Attribute(name);
  if (v && *v) return v;
  if (required) throw InputError(where + "[@" + name + "]", "missing");
  return fallback;
}

double finiteNumber(const std::string& text, const std::string& field) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  while (end && (*end == ' ' || *end == '\t')) ++end;
  if (end == begin || (end && *end != '\0') || !std::isfinite(v))
    throw InputError(field, "must be a finite number, got " + showValue(text));
  return v;
}

/// The `values` of an axis row: exactly `n` finite numbers separated by blanks.
Eigen::VectorXd rowValues(const std::string& text, int n, const std::string& field) {
  std::istringstream in(text);
  std::vector<double> v;
  std::string word;
  while (in >> word) v.push_back(finiteNumber(word, field));
  if (int(v.size()) != n)
    throw InputError(field, "must hold " + std::to_string(n) + " values (one per gauge), got " +
                                std::to_string(v.size()));
  return Eigen::Map<const Eigen::VectorXd>(v.data(), n);
}

/// Reads the rows of every `tag` element (Axis or UserAxis) into `out` in Fx..Tz order; false
/// when the calibration has none of them. Each axis must appear once.
bool readRows(const tinyxml2::XMLElement* cal, const char* tag, const std::string& where, int gauges, double fconv,
              double tconv, bool scaled, AtiMatrix& out, Vector6d* max_load) {
  out.setZero(6, gauges);
  bool seen[6] = {false, false, false, false, false, false};
  int count = 0;
  for (auto* e = cal->FirstChildElement(tag); e; e = e->NextSiblingElement(tag)) {
    const std::string here = where + "/" + tag + "[" + std::to_string(count + 1) + "]";
    const std::string name = attribute(e, "Name", here, true);
    int axis = -1;
    for (int a = 0; a < 6; ++a)
      if (name == kAtiAxes[a]) axis = a;
    if (axis < 0) throw InputError(here + "[@Name]", "must be one of Fx Fy Fz Tx Ty Tz, got " + showValue(name));
    if (seen[axis]) throw InputError(here + "[@Name]", "axis " + name + " appears twice");
    seen[axis] = true;
    ++count;
    Eigen::VectorXd row = rowValues(attribute(e, "values", here, true), gauges, here + "[@values]");
    if (scaled) {
      const double scale = finiteNumber(attribute(e, "scale", here, false, "1"), here + "[@scale]");
      if (scale == 0.0) throw InputError(here + "[@scale]", "must not be zero");
      row /= scale;
    }
    const double to_si = axis < 3 ? fconv : tconv;
    out.row(axis) = row.transpose() * to_si;
    if (max_load) (*max_load)[axis] = finiteNumber(attribute(e, "max", here, false, "0"), here + "[@max]") * to_si;
  }
  if (count == 0) return false;
  for (int a = 0; a < 6; ++a)
    if (!seen[a]) throw InputError(where + "/" + tag, std::string("missing the ") + kAtiAxes[a] + " row (a 6-axis transducer has Fx Fy Fz Tx Ty Tz)");
  return true;
}

}  // namespace

Eigen::Matrix<double, 6, 6> toolTransformMatrix(const Vector6d& t) {
  // R_ST: the tool frame rotated about its own x, then y, then z (ATI's Rx, Ry, Rz).
  const Eigen::Matrix3d R_ST = (Eigen::AngleAxisd(t[3], Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(t[4], Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(t[5], Eigen::Vector3d::UnitZ())).toRotationMatrix();
  const Eigen::Vector3d d = t.head<3>();
  Eigen::Matrix3d d_cross;
  d_cross << 0.0, -d.z(), d.y(), d.z(), 0.0, -d.x(), -d.y(), d.x(), 0.0;
  Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();
  T.topLeftCorner<3, 3>() = R_ST.transpose();
  T.bottomLeftCorner<3, 3>() = -R_ST.transpose() * d_cross;  // m_T = R^T (m_S - d x f_S)
  T.bottomRightCorner<3, 3>() = R_ST.transpose();
  return T;
}

AtiCalibration parseAtiCalibration(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(source, std::string("not a well-formed XML calibration file: ") + doc.ErrorStr());
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "FTSensor")
    throw InputError(source, "not an ATI calibration file: the root element must be <FTSensor>, got " +
                                 showValue(root ? root->Name() : "nothing"));
  AtiCalibration cal;
  cal.source = source;
  const std::string where = source + ": FTSensor";
  cal.serial = attribute(root, "Serial", where, false);
  cal.body_style = attribute(root, "BodyStyle", where, false);
  cal.family = attribute(root, "Family", where, false);
  const std::string ngauges = attribute(root, "NumGages", where, false, "6");
  const double g = finiteNumber(ngauges, where + "[@NumGages]");
  if (g != std::floor(g) || g < 6 || g > 8)
    throw InputError(where + "[@NumGages]", "must be an integer 6..8, got " + showValue(ngauges));
  cal.gauges = int(g);

  const tinyxml2::XMLElement* c = root->FirstChildElement("Calibration");
  if (!c) throw InputError(where + "/Calibration", "missing");
  const std::string cw = where + "/Calibration";
  cal.part_number = attribute(c, "PartNumber", cw, false);
  cal.cal_date = attribute(c, "CalDate", cw, false);
  cal.force_units = attribute(c, "ForceUnits", cw, true);
  cal.torque_units = attribute(c, "TorqueUnits", cw, true);
  cal.dist_units = attribute(c, "DistUnits", cw, false, "m");
  cal.angle_units = attribute(c, "AngleUnits", cw, false, "degrees");
  const double fconv = unitFactor(cal.force_units, forceUnits(), cw + "[@ForceUnits]");
  const double tconv = unitFactor(cal.torque_units, torqueUnits(), cw + "[@TorqueUnits]");
  const double dconv = unitFactor(cal.dist_units, distUnits(), cw + "[@DistUnits]");
  const double aconv = unitFactor(cal.angle_units, angleUnits(), cw + "[@AngleUnits]");

  const bool has_axis = readRows(c, "Axis", cw, cal.gauges, fconv, tconv, true, cal.basic, &cal.max_load);
  Vector6d user_max = Vector6d::Zero();
  const bool has_user = readRows(c, "UserAxis", cw, cal.gauges, fconv, tconv, false, cal.user_axis, &user_max);
  if (!has_user) cal.user_axis.resize(6, 0);
  if (!has_axis && !has_user) throw InputError(cw + "/Axis", "missing: no calibration rows (Axis or UserAxis)");

  if (const auto* t = c->FirstChildElement("BasicTransform")) {
    const char* names[6] = {"Dx", "Dy", "Dz", "Rx", "Ry", "Rz"};
    for (int i = 0; i < 6; ++i)
      cal.tool_transform[i] = finiteNumber(attribute(t, names[i], cw + "/BasicTransform", false, "0"),
                                           cw + "/BasicTransform[@" + names[i] + "]") * (i < 3 ? dconv : aconv);
  }
  cal.temperature_compensation = c->FirstChildElement("BiasSlope") || c->FirstChildElement("GainSlope");
  if (has_axis) {
    cal.matrix = toolTransformMatrix(cal.tool_transform) * cal.basic;
  } else {
    // Only the transformed rows: they are the working matrix; the basic one is not in the file.
    cal.matrix = cal.user_axis;
    cal.basic = toolTransformMatrix(cal.tool_transform).inverse() * cal.user_axis;
    cal.max_load = user_max;
  }
  // Finite numbers can overflow in SI (1e306 kN): refuse rather than compute with infinities.
  if (!cal.matrix.allFinite() || !cal.basic.allFinite() || !cal.max_load.allFinite() || !cal.tool_transform.allFinite())
    throw InputError(cw, "values beyond the range of a double once converted to SI");
  return cal;
}

AtiCalibration loadAtiCalibration(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read the calibration file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseAtiCalibration(ss.str(), path);
}

bool looksLikeAtiCalibration(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char ch = 0;
  while (in.get(ch))
    if (!std::isspace(static_cast<unsigned char>(ch))) return ch == '<';
  return false;
}

Vector6d wrenchFromGauges(const AtiCalibration& cal, const Eigen::VectorXd& volts, const Eigen::VectorXd& bias) {
  return cal.matrix * (volts - bias);
}

std::vector<std::string> gaugeVoltageColumns(int gauges) {
  std::vector<std::string> names;
  for (int i = 1; i <= gauges; ++i) names.push_back("g" + std::to_string(i) + "_V");
  return names;
}

static Eigen::MatrixXd gaugesFromTable(const CsvTable& t, int gauges) {
  const auto names = gaugeVoltageColumns(gauges);
  Eigen::MatrixXd v(t.rows(), gauges);
  for (int j = 0; j < gauges; ++j) {
    const std::size_t col = t.column(names[std::size_t(j)]);
    for (std::size_t r = 0; r < t.rows(); ++r) v(Eigen::Index(r), j) = t.number(r, col);
  }
  if (t.rows() == 0) throw InputError(t.source(), "no gauge samples (a header and at least one row)");
  return v;
}

Eigen::MatrixXd readGaugeVoltages(const std::string& path, int gauges) {
  return gaugesFromTable(CsvTable::read(path), gauges);
}
Eigen::MatrixXd parseGaugeVoltages(const std::string& text, const std::string& source, int gauges) {
  return gaugesFromTable(CsvTable::parse(text, source), gauges);
}

}  // namespace bioaware::ftsense
