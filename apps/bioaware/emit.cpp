// Printing a subcommand's result: one JSON object with --json, else a short readable summary
// (scalars as "key: value", short vectors inline, matrices and long lists by their size).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.hpp"

namespace bioaware::cli {
namespace {

constexpr std::size_t kMaxLines = 60;       // a summary fits a terminal; --json has the rest
constexpr std::size_t kInlineNumbers = 8;   // vectors up to this length are printed in full
constexpr std::size_t kListedEntries = 12;  // lists of objects: the first entries, then a count

std::string number(const Json& v) {
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
  return buf;
}

std::string scalar(const Json& v) {
  if (v.is_null()) return "-";
  if (v.is_number()) return number(v);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  return v.dump();
}

bool isScalar(const Json& v) { return !v.is_array() && !v.is_object(); }

bool allScalars(const Json& a) {
  for (const auto& e : a) if (!isScalar(e)) return false;
  return true;
}

/// A matrix: a non-empty array of equally long arrays of scalars.
bool isMatrix(const Json& a) {
  if (!a.is_array() || a.empty() || !a[0].is_array()) return false;
  for (const auto& r : a) if (!r.is_array() || r.size() != a[0].size() || !allScalars(r)) return false;
  return true;
}

std::string inlineList(const Json& a) {
  std::string out = "[";
  for (std::size_t i = 0; i < a.size(); ++i) out += (i ? ", " : "") + scalar(a[i]);
  return out + "]";
}

/// An object of scalars and short vectors on one line ("contact: yes, point_m: [..]"), or "".
std::string oneLine(const Json& o) {
  std::string out;
  for (auto it = o.begin(); it != o.end(); ++it) {
    const Json& v = it.value();
    std::string text;
    if (isScalar(v)) text = scalar(v);
    else if (v.is_array() && allScalars(v) && v.size() <= 6) text = inlineList(v);
    else return "";
    out += (out.empty() ? "" : ", ") + it.key() + ": " + text;
  }
  return out.size() <= 160 ? out : "";
}

/// ", from MIN to MAX" over the finite numbers of a list (nothing when it has none).
std::string range(const Json& a) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& e : a) {
    if (!e.is_number()) continue;
    lo = std::min(lo, e.get<double>());
    hi = std::max(hi, e.get<double>());
  }
  if (!(lo <= hi)) return "";
  return ", from " + number(Json(lo)) + " to " + number(Json(hi));
}

class Summary {
 public:
  void value(const std::string& key, const Json& v, int indent) {
    const std::string pad(static_cast<std::size_t>(indent) * 2, ' ');
    if (isScalar(v)) return line(pad + key + ": " + scalar(v));
    if (v.is_object()) {
      const std::string flat = indent >= 1 ? oneLine(v) : "";
      if (!flat.empty()) return line(pad + key + ": " + flat);
      line(pad + key + ":");
      for (auto it = v.begin(); it != v.end(); ++it) value(it.key(), it.value(), indent + 1);
      return;
    }
    if (v.empty()) return line(pad + key + ": none");
    if (allScalars(v)) {
      if (v.size() <= kInlineNumbers) return line(pad + key + ": " + inlineList(v));
      return line(pad + key + ": " + std::to_string(v.size()) + " values" + range(v));
    }
    if (isMatrix(v)) {
      if (v.size() <= 3 && v[0].size() <= 3) {
        std::string rows;
        for (const auto& r : v) rows += (rows.empty() ? "" : ", ") + inlineList(r);
        return line(pad + key + ": [" + rows + "]");
      }
      return line(pad + key + ": " + std::to_string(v.size()) + " x " + std::to_string(v[0].size()) + " matrix");
    }
    line(pad + key + ": " + std::to_string(v.size()) + (v.size() == 1 ? " entry" : " entries"));
    for (std::size_t i = 0; i < v.size() && i < kListedEntries; ++i) {
      const std::string flat = v[i].is_object() ? oneLine(v[i]) : "";
      if (!flat.empty()) line(pad + "  [" + std::to_string(i) + "] " + flat);
      else value("[" + std::to_string(i) + "]", v[i], indent + 1);
    }
    if (v.size() > kListedEntries) line(pad + "  ... " + std::to_string(v.size() - kListedEntries) + " more");
  }

  void line(const std::string& text) {
    if (lines_ < kMaxLines) out_ << text << '\n';
    else if (lines_ == kMaxLines) out_ << "... (--json prints everything)\n";
    ++lines_;
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
  std::size_t lines_ = 0;
};

}  // namespace

std::string summarize(const Json& result) {
  Summary s;
  if (result.is_object()) {
    for (auto it = result.begin(); it != result.end(); ++it) s.value(it.key(), it.value(), 0);
  } else {
    s.value("result", result, 0);
  }
  return s.str();
}

void emit(const Json& result, bool json) {
  if (json) {
    // Strings from files (a path, a header cell) may not be UTF-8: replaced, never a throw.
    std::cout << result.dump(-1, ' ', false, Json::error_handler_t::replace) << std::endl;
  } else {
    std::cout << summarize(result) << std::flush;
  }
}

}  // namespace bioaware::cli
