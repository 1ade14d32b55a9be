// Synthetic fabric frames: a soft-edged elliptic contact disc, weave, vignetting, noise.
#include "bioaware/softness/synthetic_frame.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>

#include "bioaware/core/error.hpp"

namespace bioaware::softness {
namespace {

void check(const SyntheticFrameSpec& s) {
  if (s.width < 8 || s.height < 8) throw InputError("frame.size_px", "must be at least 8x8, got " + showValue(s.width) + "x" + showValue(s.height));
  if (!(s.frame_area_mm2 > 0.0)) throw InputError("frame.frame_area_mm2", "must be > 0, got " + showValue(s.frame_area_mm2));
  if (!(s.area_mm2 >= 0.0)) throw InputError("frame.area_mm2", "must be >= 0, got " + showValue(s.area_mm2));
  if (!(s.eccentricity > 0.0)) throw InputError("frame.eccentricity", "must be > 0, got " + showValue(s.eccentricity));
  if (!(s.edge_width_px > 0.0)) throw InputError("frame.edge_width_px", "must be > 0, got " + showValue(s.edge_width_px));
}

cv::Mat render(const SyntheticFrameSpec& s, double area_mm2, std::uint64_t seed) {
  check(s);
  const double px_per_mm2 = double(s.width) * s.height / s.frame_area_mm2;
  const double area_px = area_mm2 * px_per_mm2;
  const double w = s.edge_width_px;
  // A linear ramp of width w centred on r0 covers pi*(r0^2 + w^2/12): choose r0 so the
  // covered area is exactly area_px.
  const double r0 = area_px > 0.0 ? std::sqrt(std::max(area_px / std::numbers::pi - w * w / 12.0, 0.0)) : 0.0;
  const double a = std::sqrt(s.eccentricity), b = 1.0 / a;  // axes scale; a*b = 1 keeps the area
  const double cx = s.center_x_px >= 0.0 ? s.center_x_px : 0.5 * (s.width - 1);
  const double cy = s.center_y_px >= 0.0 ? s.center_y_px : 0.5 * (s.height - 1);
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

cv::Mat syntheticFrame(const SyntheticFrameSpec& spec) { return render(spec, spec.area_mm2, spec.seed); }

cv::Mat syntheticBackground(const SyntheticFrameSpec& spec) {
  return render(spec, 0.0, spec.seed ^ 0x9e3779b97f4a7c15ULL);
}

}  // namespace bioaware::softness
