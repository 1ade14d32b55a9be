// Contact area of the fingertip on the fabric's underside, from one camera frame (ch. 4.1.2):
// the thesis's fixed-threshold red-channel binarization (4.1) and an automatic method.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace bioaware::softness {

/// Result of one segmentation. `threshold` is on the red channel (thesis method) or on the
/// background-subtracted red channel (automatic method), in 8-bit levels.
struct AreaResult {
  double area_mm2 = 0.0;  ///< contact area, (4.1) with sub-pixel pixels for the automatic method
  double pixels = 0.0;    ///< white pixels (fractional for the automatic method)
  double threshold = 0.0; ///< binarization threshold used, 0..255
  bool found = false;     ///< false when no contact region was found (area 0)
};

/// Binarization threshold as a function of crown position (ch. 4.1.2: "using a linear
/// interpolation, at each vertical position of the crown a binarization threshold was
/// associated"). Positions in m, strictly increasing; thresholds in 8-bit levels.
struct ThresholdTable {
  std::vector<double> crown_m;
  std::vector<double> threshold;
};

/// Linear interpolation of the table at `crown_m`, clamped to its ends.
/// Throws InputError when the table is empty or not increasing.
double thresholdAtCrown(const ThresholdTable& table, double crown_m);

/// (4.1) C_area = N_p * A_c / S_p: pixels of the red channel above `threshold` (all of them,
/// as the thesis counts white pixels), times the frame area over the resolution.
/// `frame` is 8-bit BGR (or single-channel, taken as the red channel).
AreaResult segmentThesis(const cv::Mat& frame, double threshold, double frame_area_mm2);

/// The same count with a plain per-pixel loop (the peer of the benchmark, and a check).
AreaResult segmentThesisNaive(const cv::Mat& frame, double threshold, double frame_area_mm2);

/// Tuning of the automatic method.
struct AutoSegmentationOptions {
  int blur_kernel_px = 5;     ///< Gaussian pre-filter (odd), removes sensor noise and weave
  int morphology_px = 5;      ///< elliptic opening then closing (odd)
  bool subpixel = true;       ///< fractional coverage of the boundary band
  double min_contrast = 12.0; ///< Otsu class means closer than this (levels): no contact
};

/// The automatic method: red channel minus a background frame (no finger; optional),
/// Gaussian blur, Otsu threshold, opening and closing, the largest connected component,
/// and a sub-pixel area (interior pixels plus the fractional coverage of the boundary
/// band, linear between the local levels inside and outside). A coarse pass (at most ~320
/// columns) finds the contact's box; the fine pass works at full resolution inside it only.
/// Workspaces are kept between frames.
class AutoSegmenter {
 public:
  explicit AutoSegmenter(AutoSegmentationOptions options = {});
  /// Background frame of the fabric without a finger (same size and type as the frames).
  void setBackground(const cv::Mat& frame);
  bool hasBackground() const { return !background_.empty(); }
  AreaResult segment(const cv::Mat& frame, double frame_area_mm2);
  /// Mask of the last contact region (CV_8U, 255 inside), for display.
  const cv::Mat& lastMask() const { return component_; }

 private:
  AutoSegmentationOptions options_;
  cv::Mat background_;  // CV_16S red channel of the background
  cv::Mat red_, signal_, small_, blurred_, binary_, labels_, stats_, centroids_, component_, component_roi_,
      inner_, outer_, band_, kernel_;
};

/// The red channel of an 8-bit BGR frame (the frame itself when single-channel).
cv::Mat redChannel(const cv::Mat& frame);

}  // namespace bioaware::softness
