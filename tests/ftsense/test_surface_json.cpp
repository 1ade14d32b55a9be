// Surface SPECs: every type read back from its own JSON, poses applied, bad fields named;
// and the sensor model file's checked fields.
#include "bioaware/ftsense/surface_json.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "bioaware/ftsense/contact.hpp"
#include "bioaware/ftsense/sensor_model.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::ftsense;

TEST(SurfaceJson, RoundTripsEveryTypeWithPose) {
  const char* specs[] = {
      R"({"type":"ellipsoid","A":[[1,0.1,0],[0,0.8,0],[0,0,0.5]],"R":0.01,"center_m":[0,0,0.002]})",
      R"({"type":"sphere","radius_m":0.02,"rotation":[[0,-1,0],[1,0,0],[0,0,1]]})",
      R"({"type":"cylinder","radius_m":0.01,"axis":[0,0,2]})",
      R"({"type":"plane","normal":[0,0,3],"offset_m":0.01})",
      R"({"type":"superquadric","semi_axes_m":[0.01,0.01,0.02],"e1":0.5,"e2":0.8})"};
  for (const char* text : specs) {
    const Surface s = surfaceFromJson(json::parse(text, "spec"), "surface");
    const Surface back = surfaceFromJson(surfaceToJson(s), "surface");
    EXPECT_EQ(s.shape.index(), back.shape.index());
    EXPECT_TRUE(test::matricesNear(s.X_SF.R_SF, back.X_SF.R_SF, 0.0));
    EXPECT_TRUE(test::matricesNear(s.X_SF.p_SF, back.X_SF.p_SF, 0.0));
    // The same press gives the same contact on both.
    Wrench w;
    w.f = Eigen::Vector3d(0.1, 0.05, -2.0);
    const ContactResult a = detectContact(s, w), b = detectContact(back, w);
    ASSERT_EQ(a.status, b.status) << text;
    if (a.contact()) {
      EXPECT_LT((a.point - b.point).norm(), 1e-12);
    }
  }
  const Surface cyl = surfaceFromJson(json::parse(specs[2], "spec"), "surface");
  EXPECT_NEAR(std::get<Cylinder>(cyl.shape).axis.norm(), 1.0, 1e-15);  // normalised
}

TEST(SurfaceJson, BadFieldsAreNamed) {
  auto bad = [](const std::string& text, const std::string& field, const std::string& detail) {
    test::expectInputError([&] { surfaceFromJson(json::parse(text, "spec"), "surface"); }, field, detail);
  };
  bad(R"({"radius_m":1})", "surface.type", "missing");
  bad(R"({"type":"cone"})", "surface.type", "'cone'");
  bad(R"({"type":"sphere","radius_m":0})", "surface.radius_m", "> 0");
  bad(R"({"type":"cylinder","radius_m":0.01,"axis":[0,0,0]})", "surface.axis", "non-zero");
  bad(R"({"type":"plane","normal":[0,0,1]})", "surface.offset_m", "missing");
  bad(R"({"type":"ellipsoid","A":[[1,0],[0,1]],"R":1})", "surface.A", "3 rows");
  bad(R"({"type":"superquadric","semi_axes_m":[0.01,-1,0.02],"e1":1,"e2":1})", "surface.semi_axes_m[1]", "> 0");
  bad(R"({"type":"superquadric","semi_axes_m":[0.01,0.01,0.02],"e1":2.5,"e2":1})", "surface.e1", "(0, 2)");
  bad(R"({"type":"sphere","radius_m":1,"center_m":[0,0]})", "surface.center_m", "3 numbers");
  bad(R"({"type":"sphere","radius_m":1,"rotation":[[1,0,0],[0,1,0],[0,0,-1]]})", "surface.rotation", "rotation");
}

TEST(SensorModelFile, LoadsAndNamesBadFields) {
  const SensorModel m = loadSensorModel(defaultSensorModelPath());
  EXPECT_EQ(m.B.rows(), 36);
  EXPECT_EQ(m.offset.size(), 36);
  EXPECT_DOUBLE_EQ(m.cube_side_m, 0.046);
  // Face frames: z out of the face, centre at half the side.
  for (const auto& f : m.faces) {
    EXPECT_NEAR(f.p_SF.norm(), 0.023, 1e-15);
    EXPECT_NEAR((f.R_SF.col(2) - f.p_SF / 0.023).norm(), 0.0, 1e-12);
  }
  const std::string path = "/tmp/bioaware_ftsense_bad_model.yaml";
  std::ifstream in(defaultSensorModelPath());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("flange_face: 6"), 14, "flange_face: 9");
  std::ofstream(path) << text;
  test::expectInputError([&] { loadSensorModel(path); }, "flange_face", "9");
}
