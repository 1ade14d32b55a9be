// Capture through cv::VideoCapture on an image sequence and an MJPEG video written here.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "bioaware/core/stop.hpp"
#include "bioaware/softness/capture.hpp"
#include "bioaware/softness/synthetic_frame.hpp"
#include "test_util.hpp"

namespace bioaware::softness {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("bioaware_softness_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(Capture, ImageSequenceAreasAndTiming) {
  const fs::path d = tempDir("seq");
  SyntheticFrameSpec s;
  const double areas[] = {0.0, 50.0, 100.0, 150.0, 200.0};
  for (int i = 0; i < 5; ++i) {
    s.area_mm2 = areas[i];
    s.seed = 10 + i;
    char name[32];
    std::snprintf(name, sizeof name, "f_%03d.png", i);
    ASSERT_TRUE(cv::imwrite((d / name).string(), i == 0 ? syntheticBackground(s) : syntheticFrame(s)));
  }
  FrameSource src((d / "f_%03d.png").string());
  const CaptureReport r = captureAreas(src, 100, s.frame_area_mm2);
  EXPECT_EQ(r.frames, 5);
  EXPECT_EQ(r.width, 320);
  ASSERT_EQ(r.area_mm2.size(), 5u);
  for (int i = 1; i < 5; ++i) EXPECT_NEAR(r.area_mm2[i], areas[i], 0.02 * areas[i]);
  EXPECT_GT(r.frame_period_mean_s, 0.0);
  EXPECT_GT(r.read_latency_mean_s, 0.0);
  fs::remove_all(d);
}

TEST(Capture, MjpegVideo) {
  const fs::path d = tempDir("avi");
  const std::string file = (d / "clip.avi").string();
  SyntheticFrameSpec s;
  {
    cv::VideoWriter w(file, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0, {s.width, s.height});
    ASSERT_TRUE(w.isOpened());
    w.write(syntheticBackground(s));
    for (int i = 1; i <= 6; ++i) {
      s.area_mm2 = 40.0 * i;
      w.write(syntheticFrame(s));
    }
  }
  FrameSource src(file);
  const CaptureReport r = captureAreas(src, 100, s.frame_area_mm2);
  EXPECT_EQ(r.frames, 7);
  // JPEG compression blurs the edge and adds blocking: a few percent.
  for (int i = 1; i <= 6; ++i) EXPECT_NEAR(r.area_mm2[i], 40.0 * i, 0.05 * 40.0 * i);
  fs::remove_all(d);
}

TEST(Capture, MissingSourceIsInputError) {
  test::expectInputError([] { FrameSource("/nonexistent/clip_%03d.png"); }, "source", "nonexistent");
}

TEST(Capture, AStopRequestEndsTheCaptureWithTheFramesRead) {
  const fs::path d = tempDir("stop");
  SyntheticFrameSpec s;
  for (int i = 0; i < 3; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "f_%03d.png", i);
    ASSERT_TRUE(cv::imwrite((d / name).string(), syntheticFrame(s)));
  }
  FrameSource src((d / "f_%03d.png").string());
  requestStop();  // as SIGTERM before the first frame
  const CaptureReport r = captureAreas(src, 100, s.frame_area_mm2);
  clearStopRequest();
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.frames, 0);  // a report, not "no frame could be read"
  FrameSource again((d / "f_%03d.png").string());
  EXPECT_FALSE(captureAreas(again, 100, s.frame_area_mm2).stopped);
  fs::remove_all(d);
}

}  // namespace
}  // namespace bioaware::softness
