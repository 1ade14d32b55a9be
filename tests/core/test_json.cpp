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

TEST(Json, EveryParseFailureIsAnInputErrorWithFieldAndPosition) {
  // A number beyond a double is nlohmann's out_of_range, not a parse_error: still bad input.
  test::expectInputError([] { json::parse(R"({"hand": "h", "preload_N": [1, 1e999]})", "stdin"); },
                         "stdin: preload_N[1]", "line 1, column 32");
  test::expectInputError([] { json::parse(R"({"a": 1e999})", "stdin"); }, "stdin: a", "number overflow");
  test::expectInputError([] { json::parse("{\n  \"a\": [1,\n  2,, 3]}", "req.json"); }, "req.json: a",
                         "line 3, column 5");
  test::expectInputError([] { json::parse("{\"a\": \"\xff\"}", "stdin"); }, "stdin", "invalid JSON at line 1");
  test::expectInputError([] { json::parse("{} x", "stdin"); }, "stdin", "column 4");
  test::expectInputError([] { json::parse("", "stdin"); }, "stdin", "invalid JSON");
  // Deep nesting is parsed without recursion and refused or read, never a crash.
  EXPECT_NO_THROW(json::parse(std::string(10000, '[') + std::string(10000, ']'), "deep"));
}

TEST(Json, MessagesStayShortWhateverTheInput) {
  const std::string big(200000, 'x');
  try {
    json::number(Json(big), "a");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_LE(std::string(e.what()).size(), kMaxErrorMessage + 8);
  }
  try {
    json::parse("[\"" + big + "", "stdin");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_LE(std::string(e.what()).size(), kMaxErrorMessage + 8);
  }
}

TEST(Json, ANumberBeyondDoubleIsAnInputError) {
  // nlohmann throws out_of_range (not parse_error) for it; found by fuzz_grasp_request.
  test::expectInputError([] { json::parse(R"({"x": 2222222222e2222222222222222222})", "request"); }, "request: x", "number overflow");
}
