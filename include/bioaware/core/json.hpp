// JSON for the CLI contract and reports (nlohmann-json, key order kept as written), with
// conversions to and from Eigen and checked reading of requests that names the field.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bioaware {

using Json = nlohmann::ordered_json;

/// A vector as a flat array; a matrix as an array of rows. NaN/Inf become null.
Json toJson(const Eigen::Ref<const Eigen::VectorXd>& v);
Json matrixToJson(const Eigen::Ref<const Eigen::MatrixXd>& m);
/// A double, or null when not finite (JSON has no NaN).
Json numberOrNull(double x);

namespace json {
/// Parse text; throws InputError(source, "invalid JSON at line L, column C: ...") on any
/// failure: a syntax error, a number beyond a double (1e999), invalid UTF-8, trailing text.
Json parse(const std::string& text, const std::string& source);
/// Required member `key` of object `j` at `path`; "missing", naming a present key that looks
/// like its misspelling ("missing (found 'preload': did you mean preload_N?)").
const Json& member(const Json& j, const std::string& key, const std::string& path);
/// The member `key` of object `j`, or nullptr when absent or null.
const Json* optional(const Json& j, const std::string& key);
/// Refuses every member of object `j` (at `path`, "" for the root) whose key is not in
/// `allowed`: InputError "<path>.<key>: unknown key 'x' (did you mean y?)" (core/keys.hpp).
/// Throws unless `j` is an object.
void onlyKeys(const Json& j, const std::string& path, const std::vector<std::string>& allowed);
double number(const Json& j, const std::string& path);  ///< finite number
Eigen::VectorXd vector(const Json& j, const std::string& path, int expected_size = -1);
Eigen::MatrixXd matrix(const Json& j, const std::string& path, int rows = -1, int cols = -1);
std::string string(const Json& j, const std::string& path);
}  // namespace json

}  // namespace bioaware
