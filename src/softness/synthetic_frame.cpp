// Synthetic fabric frames: a soft-edged elliptic contact disc, weave, vignetting, noise.
#include "bioaware/softness/synthetic_frame.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>

#include "bioaware/core/error.hpp"
#include "bioaware/core/number_text.hpp"

namespace bioaware::softness {
namespace {

constexpr double kSyntheticBytesPerPixel = 3.0 + 4.0;  // CV_8UC3 frame + CV_32F noise

/// What every render needs (cheap: the simulator renders each camera frame through it).
void checkRenderable(const SyntheticFrameSpec& s) {
  if (s.width < 8 || s.height < 8) {
    throw InputError(s.width < 8 ? "width" : "height",
                     "a frame needs at least 8 x 8 px, got " + showValue(s.width) + " x " + showValue(s.height));
  }
  const double bytes = double(s.width) * double(s.height) * kSyntheticBytesPerPixel;
  if (bytes > kMaxSyntheticFrameBytes) {
    throw InputError("width", showValue(s.width) + " x " + showValue(s.height) + " px is " + significant(bytes / (1 << 30), 3) +
                                  " GiB of memory to render; at most " + significant(kMaxSyntheticFrameBytes / (1 << 20), 3) +
                                  " MiB is rendered at once (8192 x 8192 px)");
  }
  if (!(s.frame_area_mm2 > 0.0) || !std::isfinite(s.frame_area_mm2))
    throw InputError("frame_area_mm2", "must be > 0 mm^2 and finite, got " + showValue(s.frame_area_mm2));
  if (!(s.area_mm2 >= 0.0) || !std::isfinite(s.area_mm2))
    throw InputError("area_mm2", "must be >= 0 mm^2 and finite, got " + showValue(s.area_mm2));
  if (!(s.eccentricity > 0.0) || !std::isfinite(s.eccentricity))
    throw InputError("eccentricity", "must be > 0 and finite, got " + showValue(s.eccentricity));
  if (!(s.edge_width_px > 0.0) || !std::isfinite(s.edge_width_px))
    throw InputError("edge_width_px", "must be > 0 px and finite, got " + showValue(s.edge_width_px));
}

/// The disc's nominal radius in px for `area_mm2` (the ramp's extra area taken off).
double discRadius_px(const SyntheticFrameSpec& s, double area_mm2) {
  const double area_px = area_mm2 * double(s.width) * s.height / s.frame_area_mm2, w = s.edge_width_px;
  return area_px > 0.0 ? std::sqrt(std::max(area_px / std::numbers::pi - w * w / 12.0, 0.0)) : 0.0;
}

double centreX(const SyntheticFrameSpec& s) { return s.center_x_px >= 0.0 ? s.center_x_px : 0.5 * (s.width - 1); }
double centreY(const SyntheticFrameSpec& s) { return s.center_y_px >= 0.0 ? s.center_y_px : 0.5 * (s.height - 1); }

cv::Mat render(const SyntheticFrameSpec& s, double area_mm2, std::uint64_t seed) {
  checkRenderable(s);
  const double w = s.edge_width_px;
  // A linear ramp of width w centred on r0 covers pi*(r0^2 + w^2/12): choose r0 so the
  // covered area is exactly area_mm2.
  const double r0 = discRadius_px(s, area_mm2);
  const double a = std::sqrt(s.eccentricity), b = 1.0 / a;  // axes scale; a*b = 1 keeps the area
  const double cx = centreX(s), cy = centreY(s);
  const double fx = 0.5 * (s.width - 1), fy = 0.5 * (s.height - 1);
  const double rho_max2 = fx * fx + fy * fy;
  const double k = 2.0 * std::numbers::pi / s.texture_period_px;

  cv::Mat noise(s.height, s.width, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, s.noise_std);

  cv::Mat out(s.height, s.width, CV_8UC3);
  for (int y = 0; y < s.height; ++y) {
    const float* n = noise.ptr<float>(y);
    cv::Vec3b* row = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < s.width; ++x) {
      double coverage = 0.0;
      if (r0 > 0.0) {
        const double dx = (x - cx) / a, dy = (y - cy) / b;
        const double d = std::sqrt(dx * dx + dy * dy);
        coverage = std::clamp((r0 - d) / w + 0.5, 0.0, 1.0);
      }
      const double rho2 = ((x - fx) * (x - fx) + (y - fy) * (y - fy)) / rho_max2;
      const double vig = 1.0 - s.vignetting * rho2;
      const double texture = s.texture_amplitude * std::sin(k * x) * std::sin(k * y);
      const double red = (s.background_level + (s.contact_level - s.background_level) * coverage + texture) * vig + n[x];
      row[x] = cv::Vec3b(cv::saturate_cast<uchar>(0.5 * red), cv::saturate_cast<uchar>(0.7 * red),
                         cv::saturate_cast<uchar>(red));
    }
  }
  return out;
}

}  // namespace

double largestUnclippedContact_mm2(const SyntheticFrameSpec& s) {
  // The disc with its ramp reaches r0 a + w/2 along x and r0 / a + w/2 along y from its
  // centre; the frame's pixels span [-0.5, size - 0.5].
  const double a = std::sqrt(s.eccentricity), half_edge = 0.5 * s.edge_width_px;
  const double cx = centreX(s), cy = centreY(s);
  const double room_x = std::min(cx + 0.5, s.width - 0.5 - cx) - half_edge;
  const double room_y = std::min(cy + 0.5, s.height - 0.5 - cy) - half_edge;
  if (!(room_x > 0.0) || !(room_y > 0.0)) return 0.0;
  const double r = std::min(room_x / a, room_y * a), w = s.edge_width_px;
  const double area_px = std::numbers::pi * (r * r + w * w / 12.0);
  return area_px * s.frame_area_mm2 / (double(s.width) * s.height);
}

void checkSyntheticFrameSpec(const SyntheticFrameSpec& s) {
  checkRenderable(s);
  const std::pair<const char*, double> finite[] = {
      {"center_x_px", s.center_x_px}, {"center_y_px", s.center_y_px}, {"background_level", s.background_level},
      {"contact_level", s.contact_level}, {"texture_amplitude", s.texture_amplitude}};
  for (const auto& [field, v] : finite) {
    if (!std::isfinite(v)) throw InputError(field, "must be finite, got " + showValue(v));
  }
  if (s.center_x_px >= s.width || s.center_y_px >= s.height) {
    throw InputError(s.center_x_px >= s.width ? "center_x_px" : "center_y_px",
                     "the centre (" + showValue(s.center_x_px) + ", " + showValue(s.center_y_px) + ") px lies outside the " +
                         showValue(s.width) + " x " + showValue(s.height) + " px frame");
  }
  if (!(s.vignetting >= 0.0 && s.vignetting < 1.0)) {
    throw InputError("vignetting", "must be in [0, 1) (the corners' relative fall-off), got " + showValue(s.vignetting));
  }
  if (!(s.noise_std >= 0.0) || !std::isfinite(s.noise_std)) {
    throw InputError("noise_std", "must be >= 0 levels and finite, got " + showValue(s.noise_std));
  }
  if (!(s.texture_period_px > 0.0) || !std::isfinite(s.texture_period_px)) {
    throw InputError("texture_period_px", "must be > 0 px and finite, got " + showValue(s.texture_period_px));
  }
  if (s.area_mm2 > 0.0) {
    const double largest = largestUnclippedContact_mm2(s);
    if (s.area_mm2 > largest) {
      throw InputError("area_mm2", "a contact of " + significant(s.area_mm2, 4) + " mm^2 does not fit in the frame of " +
                                       significant(s.frame_area_mm2, 4) + " mm^2 (" + showValue(s.width) + " x " +
                                       showValue(s.height) + " px): it would be clipped; at most " + significant(largest, 4) +
                                       " mm^2 fits at this centre and eccentricity");
    }
  }
}

cv::Mat syntheticFrame(const SyntheticFrameSpec& spec) { return render(spec, spec.area_mm2, spec.seed); }

cv::Mat syntheticBackground(const SyntheticFrameSpec& spec) {
  return render(spec, 0.0, spec.seed ^ 0x9e3779b97f4a7c15ULL);
}

}  // namespace bioaware::softness
