// The text overloads of the F/T model loaders read exactly what the path versions read, and
// their errors name the given source.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bioaware/ftsense/model_text.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::ftsense;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
const std::string kModels = std::string(BIOAWARE_SOURCE_DIR) + "/models/sensors/";
}  // namespace

TEST(FtsenseModelText, SensorModelsMatchTheFiles) {
  const SensorModel a = loadSensorModel(kModels + "sensorized_object.yaml");
  const SensorModel b = parseSensorModel(slurp(kModels + "sensorized_object.yaml"), "text");
  EXPECT_EQ(a.B, b.B);
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_EQ(a.flange_face, b.flange_face);
  const Nano17Model c = loadNano17Model(kModels + "ati_nano17.yaml");
  const Nano17Model d = parseNano17Model(slurp(kModels + "ati_nano17.yaml"), "text");
  EXPECT_EQ(c.range, d.range);
  EXPECT_EQ(c.resolution, d.resolution);
}

TEST(FtsenseModelText, ErrorsNameTheSource) {
  test::expectInputError([] { parseSensorModel("cube_side_m: -1\n", "request"); }, "request: cube_side_m", "-1");
  test::expectInputError([] { parseNano17Model("[", "request"); }, "request", "invalid YAML");
  test::expectInputError([] { parseCalibration("method: magic\n", "cal"); }, "cal: method", "magic");
}
