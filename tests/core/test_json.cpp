// JSON conversions and checked request reading.
#include "bioaware/core/json.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_util.hpp"

using namespace bioaware;

TEST(Json, RoundTripsMatricesAndRefusesBadFields) {
  Eigen::Matrix<double, 2, 3> m;
  m << 1, 2, 3, 4, 5, 6;
  const Json j = matrixToJson(m);
  EXPECT_EQ(j.dump(), "[[1.0,2.0,3.0],[4.0,5.0,6.0]]");
  EXPECT_EQ(json::matrix(j, "m", 2, 3), m);
  EXPECT_TRUE(toJson(Eigen::Vector2d(1, std::nan(""))).at(1).is_null());
  const Json req = json::parse(R"({"a": [1, "x"], "b": {"c": null}})", "request");
  test::expectInputError([&] { json::vector(req["a"], "a"); }, "a[1]", "'x'");
  test::expectInputError([&] { json::member(req["b"], "d", "b"); }, "b.d", "missing");
  test::expectInputError([&] { json::number(req["b"]["c"], "b.c"); }, "b.c", "null");
  test::expectInputError([] { json::parse("{", "stdin"); }, "stdin", "invalid JSON");
}

TEST(Json, ANumberBeyondDoubleIsAnInputError) {
  // nlohmann throws out_of_range (not parse_error) for it; found by fuzz_grasp_request.
  test::expectInputError([] { json::parse(R"({"x": 2222222222e2222222222222222222})", "request"); }, "request", "number overflow");
  test::expectInputError([] { json::parse("[1e999]", "line 3"); }, "line 3", "invalid JSON");
}
