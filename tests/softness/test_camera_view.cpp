// The camera view for display: PNGs of the model's frame size, the segmented area close to
// the one asked for (the synthetic disc's expected area is exact), the mask its binarization.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "bioaware/softness/camera_view.hpp"

namespace bioaware::softness {
namespace {

TEST(CameraView, RendersTheAreaAndItsMask) {
  const Fyd2Model m = defaultFyd2Model();
  const CameraView v = renderCameraView(m, 150e-6, 3);
  const cv::Mat frame = cv::imdecode(v.frame_png, cv::IMREAD_COLOR);
  const cv::Mat mask = cv::imdecode(v.mask_png, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(frame.empty());
  ASSERT_FALSE(mask.empty());
  EXPECT_EQ(frame.cols, m.sim_width_px);
  EXPECT_EQ(frame.rows, m.sim_height_px);
  EXPECT_NEAR(v.area_mm2, 150.0, 0.05 * 150.0);
  // (4.1) recomputed from the mask's white pixels.
  const double per_pixel_mm2 = m.frame_area_m2 * 1e6 / (frame.cols * frame.rows);
  EXPECT_NEAR(cv::countNonZero(mask) * per_pixel_mm2, v.area_mm2, 1e-9);
  EXPECT_GT(v.threshold, 0.0);
  EXPECT_LT(v.threshold, 255.0);
}

TEST(CameraView, NoContactAndNoCameraShowTheBareFabric) {
  const Fyd2Model m = defaultFyd2Model();
  EXPECT_NEAR(renderCameraView(m, 0.0, 1).area_mm2, 0.0, 1.0);
  EXPECT_NEAR(renderCameraView(m, std::nan(""), 1).area_mm2, 0.0, 1.0);  // a device without a camera
}

}  // namespace
}  // namespace bioaware::softness
