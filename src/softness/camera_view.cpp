// The camera view for display: a synthetic frame at the measured area and its binarization.
#include "bioaware/softness/camera_view.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bioaware/softness/contact_area.hpp"
#include "bioaware/softness/synthetic_frame.hpp"

namespace bioaware::softness {

CameraView renderCameraView(const Fyd2Model& m, double area_m2, std::uint64_t seed) {
  SyntheticFrameSpec spec;
  spec.width = m.sim_width_px;
  spec.height = m.sim_height_px;
  spec.frame_area_mm2 = m.frame_area_m2 * 1e6;
  // A device without a camera reads NaN: no contact drawn.
  spec.area_mm2 = std::isfinite(area_m2) ? std::clamp(area_m2 * 1e6, 0.0, 0.8 * spec.frame_area_mm2) : 0.0;
  spec.seed = seed;
  const cv::Mat frame = syntheticFrame(spec);
  CameraView view;
  view.threshold = 0.5 * (spec.background_level + spec.contact_level);
  view.area_mm2 = segmentThesis(frame, view.threshold, spec.frame_area_mm2).area_mm2;  // (4.1)
  cv::Mat mask;
  cv::threshold(redChannel(frame), mask, view.threshold, 255, cv::THRESH_BINARY);
  cv::imencode(".png", frame, view.frame_png);
  cv::imencode(".png", mask, view.mask_png);
  return view;
}

}  // namespace bioaware::softness
