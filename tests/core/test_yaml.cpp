// Checked YAML reading: every bad field is named with its value.
#include "bioaware/core/yaml.hpp"

#include <gtest/gtest.h>

#include "bioaware/core/error.hpp"
#include "test_util.hpp"

using bioaware::InputError;
using bioaware::yaml::loadString;

TEST(Yaml, ReadsNumbersVectorsMatrices) {
  auto f = loadString("a: 1.5\nv: [1, 2, 3]\nm: [[1, 2], [3, 4]]\nr: [-1, 2]\nname: x\n", "t.yaml");
  EXPECT_DOUBLE_EQ(f["a"].asDouble(), 1.5);
  EXPECT_EQ(f["v"].asVector(3), Eigen::Vector3d(1, 2, 3));
  Eigen::Matrix2d m;
  m << 1, 2, 3, 4;
  EXPECT_EQ(f["m"].asMatrix(2, 2), m);
  EXPECT_EQ(f["r"].asInterval(), Eigen::Vector2d(-1, 2));
  EXPECT_EQ(f["name"].asString(), "x");
  EXPECT_TRUE(f.has("a"));
  EXPECT_FALSE(f.has("b"));
}

TEST(Yaml, NamesTheFieldOfEveryError) {
  auto f = loadString("a: abc\nb: .nan\nc: -2\nv: [1, 2]\nr: [3, 1]\nl: [[1, 2], [3]]\n", "t.yaml");
  bioaware::test::expectInputError([&] { f["a"].asDouble(); }, "t.yaml: a", "abc");
  bioaware::test::expectInputError([&] { f["b"].asDouble(); }, "t.yaml: b", "finite");
  bioaware::test::expectInputError([&] { f["c"].asPositive(); }, "t.yaml: c", "-2");
  bioaware::test::expectInputError([&] { f["missing"].asDouble(); }, "t.yaml: missing", "missing");
  bioaware::test::expectInputError([&] { f["v"].asVector(3); }, "t.yaml: v", "expected 3");
  bioaware::test::expectInputError([&] { f["r"].asInterval(); }, "t.yaml: r", "exceeds");
  bioaware::test::expectInputError([&] { f["l"].asMatrix(); }, "t.yaml: l[1]", "expected 2");
  bioaware::test::expectInputError([&] { f["v"][5]; }, "t.yaml: v", "element 5");
}

TEST(Yaml, NestedPathsAndBadFiles) {
  auto f = loadString("fingers:\n  - dh: [{a_m: x}]\n", "h.yaml");
  bioaware::test::expectInputError([&] { f["fingers"][0]["dh"][0]["a_m"].asDouble(); },
                                   "h.yaml: fingers[0].dh[0].a_m", "'x'");
  bioaware::test::expectInputError([] { bioaware::yaml::loadFile("/nonexistent/x.yaml"); },
                                   "/nonexistent/x.yaml", "cannot open");
  bioaware::test::expectInputError([] { loadString("a: [1, 2", "bad.yaml"); }, "bad.yaml", "invalid YAML");
}
