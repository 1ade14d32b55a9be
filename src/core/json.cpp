// JSON conversions and checked request reading.
#include "bioaware/core/json.hpp"

#include <cmath>

#include "bioaware/core/error.hpp"

namespace bioaware {

Json numberOrNull(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json toJson(const Eigen::Ref<const Eigen::VectorXd>& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(numberOrNull(v[i]));
  return out;
}

Json matrixToJson(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  Json out = Json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) out.push_back(toJson(m.row(r).transpose()));
  return out;
}

namespace json {

namespace {
std::string kindOf(const Json& j) {
  if (j.is_null()) return "null";
  if (j.is_array()) return "an array";
  if (j.is_object()) return "an object";
  if (j.is_string()) return "'" + j.get<std::string>() + "'";
  return j.dump();
}
}  // namespace

Json parse(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, std::string("invalid JSON: ") + e.what());
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond double's range ("1e999"): found by fuzz_grasp_request (issue 20).
    throw InputError(source, std::string("invalid JSON: ") + e.what());
  }
}

const Json& member(const Json& j, const std::string& key, const std::string& path) {
  if (!j.is_object()) throw InputError(path, "expected an object, got " + kindOf(j));
  auto it = j.find(key);
  const std::string field = path.empty() ? key : path + "." + key;
  if (it == j.end()) throw InputError(field, "missing");
  return *it;
}

double number(const Json& j, const std::string& path) {
  if (!j.is_number()) throw InputError(path, "expected a number, got " + kindOf(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(path, "must be finite, got " + showValue(v));
  return v;
}

Eigen::VectorXd vector(const Json& j, const std::string& path, int expected_size) {
  if (!j.is_array()) throw InputError(path, "expected an array of numbers, got " + kindOf(j));
  if (expected_size >= 0 && j.size() != static_cast<std::size_t>(expected_size)) {
    throw InputError(path, "expected " + std::to_string(expected_size) + " numbers, got " + std::to_string(j.size()));
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) {
    v[static_cast<Eigen::Index>(i)] = number(j[i], path + "[" + std::to_string(i) + "]");
  }
  return v;
}

Eigen::MatrixXd matrix(const Json& j, const std::string& path, int rows, int cols) {
  if (!j.is_array()) throw InputError(path, "expected an array of rows, got " + kindOf(j));
  if (rows >= 0 && j.size() != static_cast<std::size_t>(rows)) {
    throw InputError(path, "expected " + std::to_string(rows) + " rows, got " + std::to_string(j.size()));
  }
  if (j.empty()) return Eigen::MatrixXd(0, std::max(cols, 0));
  if (!j[0].is_array()) throw InputError(path + "[0]", "expected a row (array), got " + kindOf(j[0]));
  const int c = cols >= 0 ? cols : static_cast<int>(j[0].size());
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), c);
  for (std::size_t r = 0; r < j.size(); ++r) {
    m.row(static_cast<Eigen::Index>(r)) = vector(j[r], path + "[" + std::to_string(r) + "]", c).transpose();
  }
  return m;
}

std::string string(const Json& j, const std::string& path) {
  if (!j.is_string()) throw InputError(path, "expected a string, got " + kindOf(j));
  return j.get<std::string>();
}

}  // namespace json
}  // namespace bioaware
