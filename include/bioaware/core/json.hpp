// JSON for the CLI contract and reports (nlohmann-json, key order kept as written), with
// conversions to and from Eigen and checked reading of requests that names the field.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

namespace bioaware {

using Json = nlohmann::ordered_json;

/// A vector as a flat array; a matrix as an array of rows. NaN/Inf become null.
Json toJson(const Eigen::Ref<const Eigen::VectorXd>& v);
Json matrixToJson(const Eigen::Ref<const Eigen::MatrixXd>& m);
/// A double, or null when not finite (JSON has no NaN).
Json numberOrNull(double x);

namespace json {
/// Parse text; throws InputError(source, "invalid JSON: ...") on a syntax error.
Json parse(const std::string& text, const std::string& source);
/// Required member `key` of object `j` at `path`.
const Json& member(const Json& j, const std::string& key, const std::string& path);
double number(const Json& j, const std::string& path);  ///< finite number
Eigen::VectorXd vector(const Json& j, const std::string& path, int expected_size = -1);
Eigen::MatrixXd matrix(const Json& j, const std::string& path, int rows = -1, int cols = -1);
std::string string(const Json& j, const std::string& path);
}  // namespace json

}  // namespace bioaware
