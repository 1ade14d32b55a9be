// JSON conversions and checked request reading.
#include "bioaware/core/json.hpp"

#include <cmath>
#include <cstring>

#include "bioaware/core/error.hpp"
#include "bioaware/core/keys.hpp"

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
  if (j.is_string()) return showValue(j.get<std::string>());
  return boundedText(j.dump(), 40);
}

std::string childPath(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

/// Records where a SAX parse failed and in which field: nlohmann's DOM exceptions do not all
/// carry the position (out_of_range 406 for 1e999), and none the member being read.
class ErrorPosition : public nlohmann::json_sax<Json> {
 public:
  std::size_t position = 0;  ///< 0-based offset of the offending token
  std::string message;

  /// "preload_N[0]", "contacts[1].point_m", "" at the root.
  std::string field() const {
    std::string out;
    for (const auto& f : frames_) {
      if (f.array) {
        if (f.next > 0) out += "[" + std::to_string(f.next - 1) + "]";
      } else if (!f.key.empty()) {
        out += (out.empty() ? "" : ".") + f.key;
      }
    }
    return out;
  }

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool key(string_t& k) override {
    if (!frames_.empty()) frames_.back().key = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& ex) override {
    // pos counts the characters read, the offending one included.
    position = pos > 0 ? pos - 1 : 0;
    message = ex.what();
    // A bad element of an array is the one about to be counted.
    if (!frames_.empty() && frames_.back().array) ++frames_.back().next;
    return false;
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t next = 0;  ///< array: elements begun
    std::string key;       ///< object: the member being read
  };
  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().next;
    return true;
  }
  bool open(bool array) {
    value();
    frames_.push_back({array, 0, {}});
    return true;
  }
  bool close() {
    if (!frames_.empty()) frames_.pop_back();
    return true;
  }
  std::vector<Frame> frames_;
};

/// "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..." ->
/// "syntax error ...": the position is given once, in our own words.
std::string plainMessage(std::string m) {
  if (m.rfind("[json.exception.", 0) == 0) {
    const auto close = m.find("] ");
    if (close != std::string::npos) m.erase(0, close + 2);
  }
  const auto colon = m.find(": ");
  if (m.rfind("parse error", 0) == 0 && colon != std::string::npos) m.erase(0, colon + 2);
  return m;
}

/// "line L, column C" (1-based) of the 0-based offset `position`.
std::string lineColumn(const std::string& text, std::size_t position) {
  const std::size_t end = std::min(position, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

Json parse(const std::string& text, const std::string& source) {
  Json result = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!result.is_discarded()) return result;
  ErrorPosition where;
  Json::sax_parse(text, &where, nlohmann::json::input_format_t::json, /*strict=*/true);
  // A number that overflows is reported at its last digit: point at its first.
  auto inNumber = [&](std::size_t i) { return i < text.size() && std::strchr("0123456789+-.eE", text[i]) && text[i] != 0; };
  while (where.position > 0 && inNumber(where.position) && inNumber(where.position - 1)) --where.position;
  const std::string field = where.field();
  throw InputError(source + (field.empty() ? "" : ": " + field),
                   "invalid JSON at " + lineColumn(text, where.position) + ": " + plainMessage(where.message));
}

const Json& member(const Json& j, const std::string& key, const std::string& path) {
  if (!j.is_object()) throw InputError(path.empty() ? "request" : path, "expected an object, got " + kindOf(j));
  auto it = j.find(key);
  if (it == j.end()) {
    std::vector<std::string> present;
    for (auto m = j.begin(); m != j.end(); ++m) present.push_back(m.key());
    throw InputError(childPath(path, key), missingKeyProblem(key, present));
  }
  return *it;
}

const Json* optional(const Json& j, const std::string& key) {
  if (!j.is_object()) return nullptr;
  auto it = j.find(key);
  return it == j.end() || it->is_null() ? nullptr : &*it;
}

void onlyKeys(const Json& j, const std::string& path, const std::vector<std::string>& allowed) {
  if (!j.is_object()) throw InputError(path.empty() ? "request" : path, "expected an object, got " + kindOf(j));
  for (auto m = j.begin(); m != j.end(); ++m) {
    bool known = false;
    for (const auto& a : allowed) known = known || a == m.key();
    if (!known) throw InputError(childPath(path, m.key()), unknownKeyProblem(m.key(), allowed));
  }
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
