// `softness area|synth|init` as typed calls: the contact area against the segmentations it
// calls, the crown's threshold and its clamp, synth's refusals (memory, clipped contacts,
// formats) against the frame it would draw, FYD Initialization, the JSON keys.
#include "bioaware/softness/area_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <set>

#include "bioaware/core/limits.hpp"
#include "bioaware/softness/frame_file.hpp"
#include "bioaware/softness/json.hpp"
#include "bioaware/softness/synth_request.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::softness;

namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bioaware_area_" + name)).string();
}

std::set<std::string> keysOf(const Json& j) {
  std::set<std::string> out;
  for (auto it = j.begin(); it != j.end(); ++it) out.insert(it.key());
  return out;
}

}  // namespace

TEST(AreaAnalysis, EachMethodIsTheSegmentationItNames) {
  SyntheticFrameSpec s;
  s.area_mm2 = 150.0;
  const cv::Mat frame = syntheticFrame(s), background = syntheticBackground(s);
  AreaRequest r;
  r.image = frame;
  r.frame_area_mm2 = s.frame_area_mm2;
  r.threshold = 118.0;
  const AreaAnalysis thesis = analyzeArea(r);
  const AreaResult direct = segmentThesis(frame, 118.0, s.frame_area_mm2);
  EXPECT_EQ(thesis.method, AreaMethod::Thesis);
  EXPECT_EQ(thesis.pixels, direct.pixels);
  EXPECT_EQ(thesis.area_mm2, direct.area_mm2);
  EXPECT_FALSE(thesis.chosen_blob.has_value());
  EXPECT_EQ(thesis.counted, "all blobs (4.1)");
  // (4.1) by hand: red channel above the threshold, times A_c / S_p.
  cv::Mat channels[3];
  cv::split(frame, channels);
  const double above = cv::countNonZero(channels[2] > 118.0);
  EXPECT_DOUBLE_EQ(thesis.area_mm2, above * s.frame_area_mm2 / (s.width * s.height));
  AreaRequest a;
  a.image = frame;
  a.frame_area_mm2 = s.frame_area_mm2;
  a.background = background;
  const AreaAnalysis automatic = analyzeArea(a);
  EXPECT_EQ(automatic.method, AreaMethod::Automatic);
  EXPECT_TRUE(automatic.found);
  EXPECT_EQ(automatic.chosen_blob, 0);
  EXPECT_NEAR(automatic.area_mm2, 150.0, 0.01 * 150.0);
  EXPECT_EQ(automatic.width, s.width);
  EXPECT_EQ(automatic.blob_count, automatic.blobs.size());
}

TEST(AreaAnalysis, TheCrownsThresholdAndItsClamp) {
  const FydModel fyd = defaultFydModel();
  AreaRequest r;
  r.image = syntheticFrame({});
  r.frame_area_mm2 = 1200.0;
  r.fyd = fyd;
  r.crown_mm = 15.0;
  const AreaAnalysis at15 = analyzeArea(r);
  EXPECT_EQ(at15.threshold, thresholdAtCrown(fyd.thresholds, 15e-3));
  EXPECT_EQ(at15.crown_mm, 15.0);
  EXPECT_FALSE(at15.clamped_from.has_value());
  r.crown_mm = 99.0;
  try {
    analyzeArea(r);
    ADD_FAILURE() << "a crown beyond the travel was run";
  } catch (const BeyondLimitsError& e) {
    EXPECT_EQ(e.field(), "crown_mm");
    EXPECT_NE(std::string(e.what()).find("crown position 99 mm beyond the FYD crown's 0\xE2\x80\x93" "30 mm"), std::string::npos)
        << e.what();
  }
  r.clamp = true;
  const AreaAnalysis clamped = analyzeArea(r);
  EXPECT_EQ(clamped.crown_mm, fyd.travel_hi_m * 1e3);
  EXPECT_EQ(clamped.clamped_from, 99.0);
  r.crown_mm = NAN;  // no nearest limit to clamp to
  test::expectInputError([&] { analyzeArea(r); }, "crown_mm", "finite");
  r.crown_mm = 10.0;
  r.threshold = 100.0;
  test::expectInputError([&] { analyzeArea(r); }, "crown_mm", "excludes threshold");
  AreaRequest t;
  t.image = r.image;
  t.frame_area_mm2 = -5.0;
  test::expectInputError([&] { analyzeArea(t); }, "frame_area_mm2", "-5");
  t.frame_area_mm2 = 1200.0;
  t.threshold = 300.0;
  test::expectInputError([&] { analyzeArea(t); }, "threshold", "300");
  AreaRequest b;
  b.image = r.image;
  b.frame_area_mm2 = 1200.0;
  b.background = cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(0));
  test::expectInputError([&] { analyzeArea(b); }, "background", "differs");
}

TEST(SyntheticFrameChecks, MemoryIsRefusedBeforeAllocation) {
  SyntheticFrameSpec s;
  s.width = s.height = 200000;
  test::expectInputError([&] { checkSyntheticFrameSpec(s); }, "width", "at most 512 MiB");
  test::expectInputError([&] { syntheticFrame(s); }, "width", "GiB");  // the renderer refuses it too
  s.width = s.height = 8192;  // 448 MiB: rendered
  EXPECT_NO_THROW(checkSyntheticFrameSpec(s));
  s.width = 4;
  test::expectInputError([&] { checkSyntheticFrameSpec(s); }, "width", "8 x 8");
}

TEST(SyntheticFrameChecks, TheLargestContactThatFitsIsDrawnWhole) {
  SyntheticFrameSpec s;  // 320 x 240 px over 1200 mm^2: 64 px per mm^2
  s.noise_std = 0.0;
  s.texture_amplitude = 0.0;
  s.vignetting = 0.0;
  // At the centre the disc's room is half the height (to the frame's edge) minus half the ramp.
  const double r = 120.0 - 0.75, expected = std::numbers::pi * (r * r + 1.5 * 1.5 / 12.0) / 64.0;
  EXPECT_NEAR(largestUnclippedContact_mm2(s), expected, 1e-9);
  s.area_mm2 = largestUnclippedContact_mm2(s);
  EXPECT_NO_THROW(checkSyntheticFrameSpec(s));
  // Drawn whole: the first and last rows are still fabric, and the disc's covered area is the request.
  const cv::Mat f = syntheticFrame(s);
  cv::Mat red[3];
  cv::split(f, red);
  double lo, hi;
  cv::minMaxLoc(red[2].row(0), &lo, &hi);
  EXPECT_LT(hi, 0.5 * (s.background_level + s.contact_level));
  cv::minMaxLoc(red[2].row(s.height - 1), &lo, &hi);
  EXPECT_LT(hi, 0.5 * (s.background_level + s.contact_level));
  cv::Mat coverage;
  red[2].convertTo(coverage, CV_64F, 1.0 / (s.contact_level - s.background_level), -s.background_level / (s.contact_level - s.background_level));
  EXPECT_NEAR(cv::sum(coverage)[0] / 64.0, s.area_mm2, 0.01 * s.area_mm2);
  s.area_mm2 *= 1.01;
  test::expectInputError([&] { checkSyntheticFrameSpec(s); }, "area_mm2", "clipped");
  s.area_mm2 = 5000.0;
  test::expectInputError([&] { checkSyntheticFrameSpec(s); }, "area_mm2", "at most 698.1 mm^2 fits");
  s.area_mm2 = 10.0;
  s.center_x_px = 400.0;
  test::expectInputError([&] { checkSyntheticFrameSpec(s); }, "center_x_px", "outside");
}

TEST(SynthRequest, FormatsAndFoldersAreNamed) {
  SynthRequest r;
  r.out = tempPath("f.txt");
  test::expectInputError([&] { writeSyntheticFrames(r); }, "out", "no image format for '.txt'");
  r.out = std::filesystem::temp_directory_path().string();
  test::expectInputError([&] { writeSyntheticFrames(r); }, "out", "is a directory");
  r.out = tempPath("no_such_folder/f.png");
  test::expectInputError([&] { writeSyntheticFrames(r); }, "out", "cannot write");
  r.out = tempPath("f.png");
  r.background_out = tempPath("b.png");
  const SynthResult out = writeSyntheticFrames(r);
  EXPECT_EQ(out.width, 320);
  const cv::Mat back = readFrame(r.out, "image");
  EXPECT_EQ(cv::norm(back, syntheticFrame(r.spec), cv::NORM_INF), 0.0);  // PNG is lossless
  test::expectInputError([] { readFrame(std::filesystem::temp_directory_path().string(), "--image"); }, "--image",
                         "is a directory");
  test::expectInputError([] { readFrame(tempPath("none.png"), "--image"); }, "--image", "no such file");
  std::filesystem::remove(r.out);
  std::filesystem::remove(r.background_out);
}

TEST(FydInitialization, TheCrownRendersTheRequestedStiffness) {
  const FydModel m = defaultFydModel();
  const FydInitialization i = initializeFyd(m, {0.118, false});
  EXPECT_NEAR(i.crown_mm, initializationCrown(m, 118.0) * 1e3, 1e-12);
  // Inverse of the characterization: k(P_ref) is the stiffness asked for (F = k(P) delta).
  EXPECT_NEAR(fydForceFromDepth(m, i.crown_mm * 1e-3, 1e-3) / 1e-3, 118.0, 1e-6 * 118.0);
  EXPECT_NEAR(i.fa_slope_N_per_mm2, 118.0 / (2 * std::numbers::pi * m.indenter_radius_m) * 1e-6, 1e-9);
  EXPECT_FALSE(i.clamped_from.has_value());
  EXPECT_THROW(initializeFyd(m, {0.5, false}), BeyondLimitsError);
  const FydInitialization c = initializeFyd(m, {0.5, true});
  EXPECT_EQ(c.clamped_from, 0.5);
  EXPECT_NEAR(c.stiffness_N_per_mm, fydStiffnessRange(m).hi * 1e-3, 1e-12);
  test::expectInputError([&] { initializeFyd(m, {NAN, true}); }, "stiffness_N_per_mm", "finite");
}

TEST(SoftnessJson, TheKeysAreTheFieldNames) {
  AreaAnalysis a;
  a.blobs.push_back({12.0, {3.0, 4.0}, {1, 2, 5, 6}});
  a.blob_count = 1;
  const Json j = toJson(a);
  EXPECT_EQ(keysOf(j), (std::set<std::string>{"area_mm2", "pixels", "threshold", "method", "found", "width", "height",
                                              "coverage", "reason", "blobs", "blob_count", "counted", "chosen_blob"}));
  EXPECT_EQ(j["blobs"][0]["centroid_px"], Json::array({3.0, 4.0}));
  EXPECT_EQ(j["blobs"][0]["box_px"], Json::array({1, 2, 5, 6}));
  EXPECT_EQ(keysOf(toJson(FydInitialization{})), (std::set<std::string>{"stiffness_N_per_mm", "crown_mm", "fa_slope_N_per_mm2", "threshold"}));
  EXPECT_EQ(keysOf(toJson(SynthResult{})), (std::set<std::string>{"out", "area_mm2", "frame_area_mm2", "width", "height"}));
  EXPECT_STREQ(toString(AreaMethod::Automatic), "automatic");
}
