// The text overloads of the FYD and FYD-2 model loaders read exactly what the path versions
// read, and their errors name the given source.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bioaware/softness/model_text.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::softness;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
const std::string kModels = std::string(BIOAWARE_SOURCE_DIR) + "/models/softness/";
}  // namespace

TEST(SoftnessModelText, FydModelsMatchTheFiles) {
  const FydModel a = loadFydModel(kModels + "fyd.yaml");
  const FydModel b = parseFydModel(slurp(kModels + "fyd.yaml"), "text");
  EXPECT_EQ(a.thresholds.crown_m, b.thresholds.crown_m);
  EXPECT_EQ(a.thresholds.threshold, b.thresholds.threshold);
  EXPECT_EQ(a.specimens.size(), b.specimens.size());
  const Fyd2Model c = loadFyd2Model(kModels + "fyd2.yaml");
  const Fyd2Model d = parseFyd2Model(slurp(kModels + "fyd2.yaml"), "text");
  EXPECT_EQ(c.lambda.x, d.lambda.x);
  EXPECT_EQ(c.lambda.y, d.lambda.y);
  EXPECT_EQ(c.finger_radius_m, d.finger_radius_m);
}

TEST(SoftnessModelText, ErrorsNameTheSource) {
  test::expectInputError([] { parseFydModel("specimens: 3\n", "request"); }, "request: specimens", "mapping");
  test::expectInputError([] { parseFyd2Model("fabric: {stretch_deg: [1], lambda_N_per_mm2: [1]}\n", "req"); },
                         "req: fabric.stretch_deg", "at least 2");
}
