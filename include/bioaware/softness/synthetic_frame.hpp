// Synthetic camera frames of the fabric's underside (LED vignetting, weave texture, noise)
// with an indentation of known area: the ground truth for segmentation tests and the simulator.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

namespace bioaware::softness {

/// What the frame shows; levels are 8-bit red-channel levels (green and blue are scaled).
struct SyntheticFrameSpec {
  int width = 320, height = 240;
  double frame_area_mm2 = 1200.0;  ///< area of the fabric the frame covers (A_c of (4.1))
  double area_mm2 = 100.0;         ///< contact area drawn (a disc; 0 = no contact)
  double center_x_px = -1.0, center_y_px = -1.0;  ///< negative: the frame centre
  double eccentricity = 1.0;       ///< ratio of the ellipse axes (area is kept)
  double background_level = 70.0;  ///< fabric far from the LEDs
  double contact_level = 160.0;    ///< indented fabric, closer to the LEDs (ch. 4.1.2)
  double edge_width_px = 1.5;      ///< width of the soft transition at the boundary
  double vignetting = 0.35;        ///< relative fall-off of the LED light at the corners
  double texture_amplitude = 6.0;  ///< weave of the fabric, levels
  double texture_period_px = 4.0;
  double noise_std = 3.0;          ///< sensor noise, levels
  std::uint64_t seed = 1;
};

/// The memory one frame may take while rendered (the BGR image and its float noise, 7 bytes a
/// pixel): a larger request is refused up front with what it would need, instead of failing
/// in OpenCV's allocator. 512 MiB holds an 8192 x 8192 frame.
inline constexpr double kMaxSyntheticFrameBytes = 512.0 * 1024.0 * 1024.0;

/// The contact area, mm^2, the largest disc of `spec`'s centre, eccentricity and edge holds
/// while it lies wholly inside the frame (0 when its centre is outside).
double largestUnclippedContact_mm2(const SyntheticFrameSpec& spec);

/// The checks of a request for a frame (the CLI's `softness synth`, Python): every field
/// finite and in range, the frame within kMaxSyntheticFrameBytes, and the contact inside the
/// frame (a clipped disc would not cover `area_mm2`). Throws InputError naming the field
/// (width, height, area_mm2, frame_area_mm2, ...), the value and the limit.
void checkSyntheticFrameSpec(const SyntheticFrameSpec& spec);

/// An 8-bit BGR frame. The disc's expected covered area is exactly `area_mm2` (the edge
/// profile is linear, symmetric about the nominal radius) when it lies inside the frame
/// (largestUnclippedContact_mm2). Throws InputError for a size below 8 x 8 or beyond
/// kMaxSyntheticFrameBytes, or a non-positive frame area, eccentricity or edge width.
cv::Mat syntheticFrame(const SyntheticFrameSpec& spec);

/// The same scene without contact (area 0) and with another noise draw: the background.
cv::Mat syntheticBackground(const SyntheticFrameSpec& spec);

}  // namespace bioaware::softness
