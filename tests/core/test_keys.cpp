// Unknown and missing keys: the edit distance against hand-counted cases, the suggestion
// of the closest key, and its use by the JSON and YAML readers.
#include "bioaware/core/keys.hpp"

#include <gtest/gtest.h>

#include "bioaware/core/json.hpp"
#include "bioaware/core/yaml.hpp"
#include "test_util.hpp"

using namespace bioaware;

TEST(Keys, EditDistanceCountsEachEdit) {
  EXPECT_EQ(editDistance("", ""), 0u);
  EXPECT_EQ(editDistance("abc", ""), 3u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);  // the textbook case: 2 substitutions, 1 insertion
  EXPECT_EQ(editDistance("preload", "preload_N"), 2u);
  EXPECT_EQ(editDistance("perload_N", "preload_N"), 1u);  // a transposition of neighbours
  EXPECT_EQ(editDistance("Preload_n", "preload_N"), 0u);  // case is not a misspelling
  EXPECT_EQ(editDistance("abc", "xyz"), 3u);
}

TEST(Keys, SuggestsTheClosestKeyOnlyWhenClose) {
  const std::vector<std::string> known = {"hand", "q_joints_rad", "contacts", "preload_N", "input"};
  EXPECT_EQ(closestKey("preload", known), "preload_N");
  EXPECT_EQ(closestKey("contact", known), "contacts");
  EXPECT_EQ(closestKey("q_joint_rad", known), "q_joints_rad");
  EXPECT_EQ(closestKey("hnad", known), "hand");
  EXPECT_EQ(closestKey("temperature", known), "");
  EXPECT_EQ(closestKey("", known), "");
  EXPECT_EQ(unknownKeyProblem("preload", known), "unknown key 'preload' (did you mean preload_N?)");
  EXPECT_NE(unknownKeyProblem("zzz", known).find("known: hand, q_joints_rad"), std::string::npos);
  EXPECT_EQ(missingKeyProblem("preload_N", {"hand", "preload"}),
            "missing (found 'preload': did you mean preload_N?)");
  EXPECT_EQ(missingKeyProblem("preload_N", {"hand"}), "missing");
}

TEST(Keys, JsonRequestsRefuseUnknownKeysWithTheSuggestion) {
  const Json req = json::parse(R"({"hand": "x", "preload": [1, 2], "contacts": [{"finger": "index", "pont_m": [0,0,0]}]})",
                               "request");
  test::expectInputError([&] { json::onlyKeys(req, "", {"hand", "preload_N", "contacts"}); }, "preload",
                         "did you mean preload_N?");
  test::expectInputError([&] { json::onlyKeys(req["contacts"][0], "contacts[0]", {"finger", "point_m"}); },
                         "contacts[0].pont_m", "did you mean point_m?");
  test::expectInputError([&] { json::member(req, "preload_N", ""); }, "preload_N",
                         "missing (found 'preload': did you mean preload_N?)");
  test::expectInputError([&] { json::onlyKeys(Json::array(), "surface", {"type"}); }, "surface", "expected an object");
  EXPECT_NO_THROW(json::onlyKeys(req, "", {"hand", "preload", "contacts"}));
}

TEST(Keys, YamlFilesRefuseUnknownKeysWithTheSuggestion) {
  const auto f = yaml::loadString("seed: 3\nfaults:\n  - kind: drop\n    start: 1\n", "plan.yaml");
  test::expectInputError([&] { f.onlyKeys({"seed", "faults"}); f["faults"][0].onlyKeys({"kind", "start_s"}); },
                         "plan.yaml: faults[0].start", "did you mean start_s?");
  test::expectInputError([&] { f.onlyKeys({"seed", "fault"}); }, "plan.yaml: faults", "did you mean fault?");
  test::expectInputError([&] { f["faults"][0]["start_s"]; }, "faults[0].start_s", "found 'start'");
  EXPECT_NO_THROW(yaml::loadString("", "empty.yaml").onlyKeys({"a"}));
  test::expectInputError([] { yaml::loadString("[1, 2]", "l.yaml").onlyKeys({"a"}); }, "l.yaml", "mapping");
  EXPECT_EQ(f.keys(), (std::vector<std::string>{"seed", "faults"}));
}
