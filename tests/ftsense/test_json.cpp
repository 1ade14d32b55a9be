// ftsense's JSON: every surface type read back from its own SPEC, poses and pads applied, bad
// fields named; contact requests and results with keys equal to the fields; the sensor model file.
#include "bioaware/ftsense/json.hpp"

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
      R"({"type":"superquadric","semi_axes_m":[0.01,0.01,0.02],"e1":0.5,"e2":0.8})",
      R"({"type":"sphere","radius_m":0.02,"pad":{"model":"hooke","thickness_m":0.003,"stiffness_N_per_m":2000}})",
      R"({"type":"plane","normal":[0,0,1],"offset_m":0.01,"pad":{"model":"quadratic","thickness_m":0.002,
          "stiffness_N_per_m":1000,"stiffness_N_per_m2":5e5}})",
      R"({"type":"ellipsoid","semi_axes_m":[0.01,0.012,0.02],"pad":{"model":"power","thickness_m":0.002,
          "force_at_thickness_N":20,"exponent":1.5}})"};
  for (const char* text : specs) {
    const Surface s = surfaceFromJson(json::parse(text, "spec"), "surface");
    const Surface back = surfaceFromJson(surfaceToJson(s), "surface");
    EXPECT_EQ(s.shape.index(), back.shape.index());
    EXPECT_TRUE(test::matricesNear(s.rotation, back.rotation, 0.0));
    EXPECT_TRUE(test::matricesNear(s.center_m, back.center_m, 0.0));
    EXPECT_EQ(s.pad.model, back.pad.model);
    EXPECT_EQ(s.pad.thickness_m, back.pad.thickness_m);
    // The same press gives the same contact on both.
    const SensorWrench w{Eigen::Vector3d(0.1, 0.05, -2.0), Eigen::Vector3d::Zero()};
    const ContactResult a = contact(s, w), b = contact(back, w);
    ASSERT_EQ(a.status, b.status) << text;
    if (a.contact()) {
      EXPECT_LT((a.point_m - b.point_m).norm(), 1e-12);
      EXPECT_EQ(a.indentation_m, b.indentation_m);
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
  bad(R"({"type":"sphere","radius_m":0.01,"pad":{"model":"rubber"}})", "surface.pad.model", "'rubber'");
  bad(R"({"type":"sphere","radius_m":0.01,"pad":{"model":"hooke","thickness_m":0.001}})",
      "surface.pad.stiffness_N_per_m", "missing");
  bad(R"({"type":"sphere","radius_m":0.01,"pad":{"model":"hooke","thickness_m":0.001,"stiffness_N_per_m":-5}})",
      "surface.pad.stiffness_N_per_m", "-5");
  bad(R"({"type":"sphere","radius_m":0.01,"pad":{"model":"hooke","thickness_m":0.02,"stiffness_N_per_m":5}})",
      "surface.pad.thickness_m", "smaller");
  bad(R"({"type":"plane","normal":[0,0,1],"offset_m":0,"pad":{"model":"power","thickness_m":0.001,
       "force_at_thickness_N":10,"exponent":0}})", "surface.pad.exponent", "> 0");
  bad(R"({"type":"sphere","radius_m":0.01,"pad":{"model":"hooke","thickness_m":0.001,"stiffness_N_per_m":5,"k":1}})",
      "surface.pad.k", "unknown");
  bad(R"({"type":"ellipsoid","semi_axes_m":[0.01,0,0.02]})", "surface.semi_axes_m[1]", "> 0");
  bad(R"({"type":"ellipsoid","semi_axes_m":[0.01,0.01,0.02],"A":[[1,0,0],[0,1,0],[0,0,1]],"R":1})", "surface.A",
      "either");
}

TEST(ContactJson, RequestAndResultKeysAreTheFieldNames) {
  const Json request = json::parse(R"({"surface":{"type":"sphere","radius_m":0.02},"friction_coefficient":0.5,
      "min_force_N":0.1,"wrenches":[[0.5,0,-2,0,0.01,0.001],[0,0,-0.01,0,0,0],[3,0,-2,0,0.06,0]]})", "stdin");
  const ContactRequest r = contactRequestFromJson(request);
  EXPECT_EQ(r.options.min_force_N, 0.1);
  EXPECT_EQ(r.options.friction_coefficient, 0.5);
  ASSERT_EQ(r.wrenches.size(), 3u);
  const Json out = contactRequest(request);
  const Json& a = out["results"][0];
  // f = (0.5, 0, -2) straight down the sphere's axis at the top: f_n = 2, f_t = 0.5.
  EXPECT_EQ(a["status"], "ok");
  EXPECT_EQ(a["reason"], "contact");
  EXPECT_NEAR(a["normal_force_N"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(a["tangential_force_N"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(a["friction_ratio"].get<double>(), 0.25, 1e-12);
  EXPECT_NEAR(a["torsion_Nm"].get<double>(), 0.001, 1e-12);
  EXPECT_NEAR(a["normal_torque_Nm"].get<double>(), 0.001, 1e-12);
  EXPECT_EQ(a["inside_friction_cone"], true);
  EXPECT_EQ(a["indentation_m"], 0.0);
  EXPECT_EQ(a["iterations"], 0);
  EXPECT_LT(a["residual"].get<double>(), 1e-14);
  for (const char* key : {"contact", "point_m", "force_N", "normal"}) EXPECT_TRUE(a.contains(key)) << key;
  EXPECT_EQ(out["results"][1]["status"], "force_below_threshold");
  EXPECT_EQ(out["results"][1]["contact"], false);
  EXPECT_EQ(out["results"][2]["inside_friction_cone"], false);  // f_t / f_n = 1.5 > 0.5
  test::expectInputError(
      [&] { contactRequestFromJson(json::parse(R"({"surface":{"type":"sphere","radius_m":1},"friction_coefficient":-1,
            "wrenches":[]})", "stdin")); }, "friction_coefficient", "-1");
  // Without a friction coefficient there is no cone verdict.
  const Json plain = contactRequest(json::parse(R"({"surface":{"type":"sphere","radius_m":0.02},
      "wrenches":[[0.5,0,-2,0,0.01,0.001]]})", "stdin"));
  EXPECT_FALSE(plain["results"][0].contains("inside_friction_cone"));
}

TEST(SensorModelFile, LoadsAndNamesBadFields) {
  const SensorModel m = loadSensorModel(defaultSensorModelPath());
  EXPECT_EQ(m.B.rows(), 36);
  EXPECT_EQ(m.offset.size(), 36);
  EXPECT_DOUBLE_EQ(m.cube_side_m, 0.046);
  // Face frames: z out of the face, centre at half the side.
  for (const auto& f : m.faces) {
    EXPECT_NEAR(f.p_SF_m.norm(), 0.023, 1e-15);
    EXPECT_NEAR((f.R_SF.col(2) - f.p_SF_m / 0.023).norm(), 0.0, 1e-12);
  }
  const std::string path = "/tmp/bioaware_ftsense_bad_model.yaml";
  std::ifstream in(defaultSensorModelPath());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("flange_face: 6"), 14, "flange_face: 9");
  std::ofstream(path) << text;
  test::expectInputError([&] { loadSensorModel(path); }, "flange_face", "9");
}
