// Segmentation against synthetic frames of known area: the thesis's method and the automatic one.
#include <gtest/gtest.h>

#include <cmath>

#include "bioaware/softness/contact_area.hpp"

#include <opencv2/imgproc.hpp>
#include "bioaware/softness/synthetic_frame.hpp"
#include "test_util.hpp"

namespace bioaware::softness {
namespace {

TEST(SyntheticFrame, NoiselessDiscCoversTheRequestedArea) {
  SyntheticFrameSpec s;
  s.noise_std = 0.0, s.texture_amplitude = 0.0, s.vignetting = 0.0;
  s.background_level = 0.0, s.contact_level = 200.0;
  s.area_mm2 = 150.0;
  const cv::Mat f = syntheticFrame(s);
  // Sum of the red channel / contact level = covered pixels (independent of any segmentation).
  const double covered = cv::sum(redChannel(f))[0] / 200.0;
  const double expected = 150.0 * 320 * 240 / 1200.0;
  EXPECT_NEAR(covered, expected, 0.01 * expected);
}

TEST(ThresholdTable, InterpolatesLinearlyAndClamps) {
  ThresholdTable t{{0.0, 0.01, 0.03}, {100.0, 120.0, 160.0}};
  EXPECT_DOUBLE_EQ(thresholdAtCrown(t, 0.005), 110.0);
  EXPECT_DOUBLE_EQ(thresholdAtCrown(t, 0.02), 140.0);
  EXPECT_DOUBLE_EQ(thresholdAtCrown(t, -1.0), 100.0);
  EXPECT_DOUBLE_EQ(thresholdAtCrown(t, 1.0), 160.0);
  test::expectInputError([] { thresholdAtCrown({{0.0, 0.0}, {1.0, 2.0}}, 0.0); }, "crown_m[1]", "increase");
}

TEST(SegmentThesis, CountsRedPixelsAboveThreshold) {
  cv::Mat f(10, 20, CV_8UC3, cv::Scalar(0, 0, 50));
  f(cv::Rect(0, 0, 5, 2)).setTo(cv::Scalar(255, 255, 200));  // 10 bright red pixels
  f(cv::Rect(10, 5, 1, 1)).setTo(cv::Scalar(255, 255, 10));  // bright blue/green, dark red: not counted
  const AreaResult r = segmentThesis(f, 100.0, 200.0);
  EXPECT_DOUBLE_EQ(r.pixels, 10.0);
  EXPECT_DOUBLE_EQ(r.area_mm2, 10.0 * 200.0 / 200.0);  // (4.1) with A_c / S_p = 1 mm^2
  const AreaResult n = segmentThesisNaive(f, 100.0, 200.0);
  EXPECT_DOUBLE_EQ(n.pixels, r.pixels);
}

TEST(SegmentThesis, NaiveLoopAgreesOnSyntheticFrames) {
  SyntheticFrameSpec s;
  for (double a : {20.0, 80.0, 300.0}) {
    s.area_mm2 = a;
    const cv::Mat f = syntheticFrame(s);
    EXPECT_DOUBLE_EQ(segmentThesis(f, 110.0, s.frame_area_mm2).pixels, segmentThesisNaive(f, 110.0, s.frame_area_mm2).pixels);
  }
}

TEST(SegmentAuto, RecoversKnownAreaWithinOnePercent) {
  AutoSegmenter seg;
  SyntheticFrameSpec s;
  seg.setBackground(syntheticBackground(s));
  for (double a : {30.0, 100.0, 250.0, 400.0}) {
    s.area_mm2 = a;
    s.seed = std::uint64_t(a);
    const AreaResult r = seg.segment(syntheticFrame(s), s.frame_area_mm2);
    ASSERT_TRUE(r.found);
    EXPECT_NEAR(r.area_mm2, a, 0.01 * a) << "area " << a;
  }
}

TEST(SegmentAuto, OffCentreEllipseAndNoBackground) {
  AutoSegmenter seg;
  SyntheticFrameSpec s;
  s.area_mm2 = 120.0, s.center_x_px = 120, s.center_y_px = 100, s.eccentricity = 1.6;
  const AreaResult r = seg.segment(syntheticFrame(s), s.frame_area_mm2);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.area_mm2, 120.0, 0.03 * 120.0);
}

TEST(SegmentAuto, BeatsTheFixedThresholdUnderVignetting) {
  // A fixed threshold tuned for the centre miscounts when the lighting changes; Otsu adapts.
  SyntheticFrameSpec s;
  s.area_mm2 = 200.0, s.vignetting = 0.5, s.contact_level = 120.0;
  const cv::Mat f = syntheticFrame(s);
  AutoSegmenter seg;
  seg.setBackground(syntheticBackground(s));
  const double auto_err = std::abs(seg.segment(f, s.frame_area_mm2).area_mm2 - 200.0);
  const double thesis_err = std::abs(segmentThesis(f, 130.0, s.frame_area_mm2).area_mm2 - 200.0);
  EXPECT_LT(auto_err, 2.0);
  EXPECT_GT(thesis_err, 5.0 * auto_err);
}

TEST(SegmentAuto, NoContactGivesNoArea) {
  AutoSegmenter seg;
  SyntheticFrameSpec s;
  seg.setBackground(syntheticBackground(s));
  s.area_mm2 = 0.0;
  const AreaResult r = seg.segment(syntheticFrame(s), s.frame_area_mm2);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.area_mm2, 0.0);
}

TEST(SegmentAuto, LargeFrame) {
  AutoSegmenter seg;
  SyntheticFrameSpec s;
  s.width = 1280, s.height = 1024, s.frame_area_mm2 = 1600.0, s.area_mm2 = 220.0, s.edge_width_px = 4.0;
  seg.setBackground(syntheticBackground(s));
  const AreaResult r = seg.segment(syntheticFrame(s), s.frame_area_mm2);
  EXPECT_NEAR(r.area_mm2, 220.0, 0.01 * 220.0);
}

TEST(SegmentAuto, BadInputsNameTheField) {
  AutoSegmenter seg;
  test::expectInputError([&] { seg.segment(cv::Mat(), 1.0); }, "frame", "empty");
  test::expectInputError([&] { seg.segment(cv::Mat(4, 4, CV_8UC3), -1.0); }, "frame_area_mm2", "-1");
  test::expectInputError([] { AutoSegmenter(AutoSegmentationOptions{4, 5, true, 12.0}); }, "blur_kernel_px", "4");
  seg.setBackground(cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(0)));
  test::expectInputError([&] { seg.segment(cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(0)), 1.0); }, "background", "4x4");
}

TEST(ContactPlausibility, WhiteAndInvertedFramesAreNoContact) {
  SyntheticFrameSpec s;
  s.area_mm2 = 150.0;
  const cv::Mat white(s.height, s.width, CV_8UC3, cv::Scalar::all(255));
  // The thesis count: every pixel above the threshold, so the whole frame: no plausible contact.
  const AreaResult t = segmentThesis(white, 110.0, s.frame_area_mm2);
  EXPECT_FALSE(t.found);
  EXPECT_EQ(t.area_mm2, 0.0);
  EXPECT_DOUBLE_EQ(t.coverage, 1.0);
  EXPECT_NE(std::string(t.reason).find("covers most of the frame"), std::string::npos);
  EXPECT_FALSE(segmentThesisNaive(white, 110.0, s.frame_area_mm2).found);
  const AreaResult none = segmentThesis(cv::Mat(s.height, s.width, CV_8UC3, cv::Scalar::all(0)), 110.0, s.frame_area_mm2);
  EXPECT_FALSE(none.found);
  EXPECT_STREQ(none.reason, "no pixel above the threshold");
  // The automatic method: a uniform frame has no contrast; an inverted one (a dark contact
  // on bright fabric) makes the fabric the bright region, covering most of the frame.
  AutoSegmenter seg;
  const AreaResult u = seg.segment(white, s.frame_area_mm2);
  EXPECT_FALSE(u.found);
  EXPECT_NE(std::string(u.reason).find("no contrast"), std::string::npos);
  cv::Mat inverted;
  cv::bitwise_not(syntheticFrame(s), inverted);
  const AreaResult inv = seg.segment(inverted, s.frame_area_mm2);
  EXPECT_FALSE(inv.found);
  EXPECT_GT(inv.coverage, kMaxContactCoverage);
  EXPECT_EQ(inv.area_mm2, 0.0);
  // The frame as it should be is a contact well below the bound.
  const AreaResult ok = seg.segment(syntheticFrame(s), s.frame_area_mm2);
  EXPECT_TRUE(ok.found);
  EXPECT_STREQ(ok.reason, "");
  EXPECT_NEAR(ok.coverage, 150.0 / s.frame_area_mm2, 0.02);
}

TEST(ContactPlausibility, EveryBlobIsListedLargestFirst) {
  // Two bright discs (radii 12 and 24 px) on a dark frame.
  cv::Mat f(240, 320, CV_8UC3, cv::Scalar(20, 20, 30));
  cv::circle(f, {80, 120}, 12, cv::Scalar(220, 220, 220), cv::FILLED);
  cv::circle(f, {220, 100}, 24, cv::Scalar(220, 220, 220), cv::FILLED);
  const double frame_area = 320.0 * 240.0;  // 1 mm^2 a pixel
  const auto blobs = thesisBlobs(f, 100.0, frame_area);
  ASSERT_EQ(blobs.size(), 2u);
  EXPECT_GT(blobs[0].area_mm2, blobs[1].area_mm2);
  EXPECT_NEAR(blobs[0].centroid_px[0], 220.0, 0.5);
  EXPECT_NEAR(blobs[1].centroid_px[1], 120.0, 0.5);
  // The thesis method counts both; the blobs' areas add up to its count.
  const AreaResult t = segmentThesis(f, 100.0, frame_area);
  EXPECT_DOUBLE_EQ(blobs[0].area_mm2 + blobs[1].area_mm2, t.area_mm2);
  // The automatic method weighs both and keeps the larger (blob 0).
  AutoSegmenter seg;
  const AreaResult a = seg.segment(f, frame_area);
  ASSERT_TRUE(a.found);
  ASSERT_EQ(seg.lastBlobs().size(), 2u);
  EXPECT_NEAR(seg.lastBlobs()[0].centroid_px[0], 220.0, 1.0);
  EXPECT_NEAR(a.area_mm2, 3.14159265 * 24 * 24, 0.06 * 3.14159265 * 24 * 24);
}

}  // namespace
}  // namespace bioaware::softness
