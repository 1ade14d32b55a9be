// The JSON of the psychophysics results: keys equal to field names, NaN and absent values as
// null, the shapes `bioaware psychophysics ... --json` prints.
#include "bioaware/psychophysics/json.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace bioaware;
using namespace bioaware::psychophysics;

namespace {
std::vector<std::string> keysOf(const Json& j) {
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  return keys;
}
}  // namespace

TEST(PsychophysicsJson, IntervalsAsObjectAndAsPair) {
  const Interval i{0.25, 0.75};
  EXPECT_EQ(toJson(i), (Json{{"lower", 0.25}, {"upper", 0.75}}));  // `psychophysics ci`
  EXPECT_EQ(intervalPair(i), Json::array({0.25, 0.75}));
  EXPECT_EQ(intervalPair({NAN, 1.0}), Json::array({nullptr, 1.0}));
}

TEST(PsychophysicsJson, ProportionEstimateKeysAreItsFields) {
  const auto e = estimateProportion(17, 30);
  const auto j = toJson(e);
  EXPECT_EQ(keysOf(j), (std::vector<std::string>{"n", "correct", "mean_correct", "wald_95", "wilson_95"}));
  EXPECT_EQ(j["n"], 30);
  EXPECT_EQ(j["correct"], 17);
  EXPECT_EQ(j["mean_correct"].get<double>(), e.mean_correct);
  EXPECT_EQ(j["wald_95"][0].get<double>(), e.wald_95.lower);
  EXPECT_EQ(j["wilson_95"][1].get<double>(), e.wilson_95.upper);
  const auto empty = toJson(estimateProportion(0, 0));
  EXPECT_TRUE(empty["mean_correct"].is_null());
  EXPECT_TRUE(empty["wilson_95"][0].is_null());
}
