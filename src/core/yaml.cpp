// Checked YAML field access: every failure names the field path and the value found.
#include "bioaware/core/yaml.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "bioaware/core/error.hpp"
#include "bioaware/core/keys.hpp"
#include "bioaware/core/text_file.hpp"

namespace bioaware::yaml {
namespace {

std::string scalarText(const YAML::Node& node) {
  if (node.IsScalar()) return showValue(node.Scalar());
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a mapping";
  return "null";
}

/// The path as a message's field: the root "file.yaml: " without its trailing ": ".
std::string fieldName(const std::string& path) {
  return path.size() >= 2 && path.compare(path.size() - 2, 2, ": ") == 0 ? path.substr(0, path.size() - 2) : path;
}

std::string childPath(const std::string& parent, const std::string& key) {
  if (parent.empty()) return key;
  const auto colon = parent.rfind(": ");
  // "file.yaml: " alone (the root) takes the key without a dot.
  if (colon != std::string::npos && colon + 2 == parent.size()) return parent + key;
  return parent + "." + key;
}

}  // namespace

Field Field::operator[](const std::string& key) const {
  if (asked) (*asked)[path].insert(key);
  if (!node.IsMap()) throw InputError(fieldName(path), "expected a mapping with '" + key + "', got " + scalarText(node));
  YAML::Node child = node[key];
  if (!child.IsDefined() || child.IsNull()) throw InputError(childPath(path, key), missingKeyProblem(key, keys()));
  return {child, childPath(path, key), asked};
}

std::vector<std::string> Field::keys() const {
  std::vector<std::string> out;
  if (!node.IsMap()) return out;
  for (auto it = node.begin(); it != node.end(); ++it) {
    out.push_back(it->first.IsScalar() ? it->first.Scalar() : std::string("(a non-scalar key)"));
  }
  return out;
}

void Field::onlyKeys(const std::vector<std::string>& allowed) const {
  if (node.IsNull()) return;
  if (!node.IsMap()) throw InputError(fieldName(path), "expected a mapping of keys to values, got " + scalarText(node));
  for (const std::string& key : keys()) {
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) throw InputError(childPath(path, key), unknownKeyProblem(key, allowed));
  }
}

Field Field::operator[](std::size_t i) const {
  if (!node.IsSequence()) throw InputError(fieldName(path), "expected a sequence, got " + scalarText(node));
  if (i >= node.size()) throw InputError(fieldName(path), "has " + std::to_string(node.size()) + " elements, element " + std::to_string(i) + " requested");
  return {node[i], path + "[" + std::to_string(i) + "]", asked};
}

bool Field::has(const std::string& key) const {
  if (asked) (*asked)[path].insert(key);
  if (!node.IsMap()) return false;
  YAML::Node child = node[key];
  return child.IsDefined() && !child.IsNull();
}

void Field::refuseUnreadKeys() const {
  if (!asked) return;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) Field{node[i], path + "[" + std::to_string(i) + "]", asked}.refuseUnreadKeys();
    return;
  }
  if (!node.IsMap()) return;
  const auto it = asked->find(path);
  if (it == asked->end()) return;  // never entered: nothing known about its keys
  const std::vector<std::string> known(it->second.begin(), it->second.end());
  for (const std::string& key : keys()) {
    if (!it->second.count(key)) throw InputError(childPath(path, key), unknownKeyProblem(key, known));
    Field{node[key], childPath(path, key), asked}.refuseUnreadKeys();
  }
}

std::size_t Field::size() const {
  if (!node.IsSequence()) throw InputError(fieldName(path), "expected a sequence, got " + scalarText(node));
  return node.size();
}

double Field::asDouble() const {
  if (!node.IsScalar()) throw InputError(fieldName(path), "expected a number, got " + scalarText(node));
  const std::string& text = node.Scalar();
  double value = 0.0;
  // yaml-cpp accepts ".nan"/".inf"; plain "nan" goes through strtod below. Both are refused.
  if (!YAML::convert<double>::decode(node, value)) {
    errno = 0;
    char* end = nullptr;
    std::strtod(text.c_str(), &end);
    if (errno == ERANGE && end != text.c_str() && *end == '\0')
      throw InputError(fieldName(path), "number out of range of a double, got " + showValue(text));
    throw InputError(fieldName(path), "expected a number, got " + showValue(text));
  }
  if (!std::isfinite(value)) throw InputError(fieldName(path), "must be finite, got " + showValue(text));
  return value;
}

double Field::asPositive() const {
  const double v = asDouble();
  if (!(v > 0.0)) throw InputError(fieldName(path), "must be positive, got " + showValue(v));
  return v;
}

double Field::asNonNegative() const {
  const double v = asDouble();
  if (v < 0.0) throw InputError(fieldName(path), "must not be negative, got " + showValue(v));
  return v;
}

int Field::asInt() const {
  if (!node.IsScalar()) throw InputError(fieldName(path), "expected an integer, got " + scalarText(node));
  int value = 0;
  if (!YAML::convert<int>::decode(node, value)) {
    throw InputError(fieldName(path), "expected an integer, got " + showValue(node.Scalar()));
  }
  return value;
}

bool Field::asBool() const {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    throw InputError(fieldName(path), "expected true or false, got " + scalarText(node));
  }
  return value;
}

std::string Field::asString() const {
  if (!node.IsScalar()) throw InputError(fieldName(path), "expected a string, got " + scalarText(node));
  return node.Scalar();
}

Eigen::VectorXd Field::asVector(int expected_size) const {
  const std::size_t n = size();
  if (expected_size >= 0 && n != static_cast<std::size_t>(expected_size)) {
    throw InputError(fieldName(path), "expected " + std::to_string(expected_size) + " numbers, got " + std::to_string(n));
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) v[static_cast<Eigen::Index>(i)] = (*this)[i].asDouble();
  return v;
}

Eigen::MatrixXd Field::asMatrix(int expected_rows, int expected_cols) const {
  const std::size_t rows = size();
  if (expected_rows >= 0 && rows != static_cast<std::size_t>(expected_rows)) {
    throw InputError(fieldName(path), "expected " + std::to_string(expected_rows) + " rows, got " + std::to_string(rows));
  }
  if (rows == 0) return Eigen::MatrixXd(0, std::max(expected_cols, 0));
  const std::size_t cols = (*this)[0].size();
  if (expected_cols >= 0 && cols != static_cast<std::size_t>(expected_cols)) {
    throw InputError(path + "[0]", "expected " + std::to_string(expected_cols) + " columns, got " + std::to_string(cols));
  }
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (std::size_t r = 0; r < rows; ++r) {
    m.row(static_cast<Eigen::Index>(r)) = (*this)[r].asVector(static_cast<int>(cols)).transpose();
  }
  return m;
}

Eigen::Vector2d Field::asInterval() const {
  const Eigen::VectorXd v = asVector(2);
  if (v[0] > v[1]) {
    throw InputError(fieldName(path), "lower bound " + showValue(v[0]) + " exceeds upper bound " + showValue(v[1]));
  }
  return v;
}

Field loadFile(const std::string& path) {
  const std::string text = readTextFile(path);  // a directory named as one, not "cannot open"
  try {
    return {YAML::Load(text), path + ": ", std::make_shared<KeyLog>()};
  } catch (const YAML::ParserException& e) {
    throw InputError(fieldName(path), std::string("invalid YAML: ") + e.what());
  }
}

Field loadString(const std::string& text, const std::string& source) {
  try {
    return {YAML::Load(text), source + ": ", std::make_shared<KeyLog>()};
  } catch (const YAML::ParserException& e) {
    throw InputError(source, std::string("invalid YAML: ") + e.what());
  }
}

}  // namespace bioaware::yaml
