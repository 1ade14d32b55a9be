// Contact-area segmentation: the thesis's red-channel threshold (4.1) and the automatic
// background-subtraction + Otsu + morphology + largest component + sub-pixel method.
#include "bioaware/softness/contact_area.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "bioaware/core/error.hpp"

namespace bioaware::softness {
namespace {

void checkFrame(const cv::Mat& frame, double frame_area_mm2) {
  if (frame.empty()) throw InputError("frame", "is empty");
  if (frame.depth() != CV_8U || (frame.channels() != 1 && frame.channels() != 3)) {
    throw InputError("frame", "must be 8-bit gray or BGR, got type " + showValue(frame.type()));
  }
  if (!(frame_area_mm2 > 0.0)) throw InputError("frame_area_mm2", "must be > 0, got " + showValue(frame_area_mm2));
}

double pixelArea(const cv::Mat& frame, double frame_area_mm2) {
  return frame_area_mm2 / (double(frame.rows) * frame.cols);  // A_c / S_p of (4.1)
}

constexpr const char* kTooLarge =
    "the bright region covers most of the frame: no plausible contact (a white or inverted frame, or a threshold below the fabric's level)";

/// The thesis count's verdict: found when some pixel and at most kMaxContactCoverage of them.
void judgeCount(AreaResult& r, double frame_pixels) {
  r.coverage = r.pixels / frame_pixels;
  r.found = r.pixels > 0 && r.coverage <= kMaxContactCoverage;
  if (r.pixels <= 0) r.reason = "no pixel above the threshold";
  else if (!r.found) r.reason = kTooLarge;
  if (!r.found) r.area_mm2 = 0.0;
}

}  // namespace

cv::Mat redChannel(const cv::Mat& frame) {
  if (frame.channels() == 1) return frame;
  cv::Mat red;
  cv::extractChannel(frame, red, 2);  // OpenCV frames are BGR
  return red;
}

double thresholdAtCrown(const ThresholdTable& table, double crown_m) {
  const auto& p = table.crown_m;
  if (p.empty() || p.size() != table.threshold.size()) {
    throw InputError("threshold_table", "needs equally many positions and thresholds, got " +
                                            showValue(p.size()) + " and " + showValue(table.threshold.size()));
  }
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (!(p[i] > p[i - 1])) throw InputError("threshold_table.crown_m[" + std::to_string(i) + "]", "must increase, got " + showValue(p[i]));
  }
  if (crown_m <= p.front()) return table.threshold.front();
  if (crown_m >= p.back()) return table.threshold.back();
  const auto it = std::upper_bound(p.begin(), p.end(), crown_m);
  const std::size_t i = std::size_t(it - p.begin());
  const double t = (crown_m - p[i - 1]) / (p[i] - p[i - 1]);
  return table.threshold[i - 1] + t * (table.threshold[i] - table.threshold[i - 1]);
}

AreaResult segmentThesis(const cv::Mat& frame, double threshold, double frame_area_mm2) {
  checkFrame(frame, frame_area_mm2);
  cv::Mat white;
  cv::threshold(redChannel(frame), white, threshold, 255, cv::THRESH_BINARY);  // red > T
  AreaResult r;
  r.pixels = cv::countNonZero(white);                       // N_p
  r.area_mm2 = r.pixels * pixelArea(frame, frame_area_mm2);  // (4.1)
  r.threshold = threshold;
  judgeCount(r, double(frame.rows) * frame.cols);
  return r;
}

AreaResult segmentThesisNaive(const cv::Mat& frame, double threshold, double frame_area_mm2) {
  checkFrame(frame, frame_area_mm2);
  const int c = frame.channels(), red = c == 3 ? 2 : 0;
  long count = 0;
  for (int y = 0; y < frame.rows; ++y) {
    const uchar* row = frame.ptr<uchar>(y);
    for (int x = 0; x < frame.cols; ++x) count += row[x * c + red] > threshold ? 1 : 0;
  }
  AreaResult r;
  r.pixels = double(count);
  r.area_mm2 = r.pixels * pixelArea(frame, frame_area_mm2);
  r.threshold = threshold;
  judgeCount(r, double(frame.rows) * frame.cols);
  return r;
}

std::vector<ContactBlob> contactBlobs(const cv::Mat& mask, double frame_area_mm2, int min_pixels) {
  if (mask.empty() || mask.type() != CV_8U) throw InputError("mask", "must be a non-empty 8-bit single-channel image");
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const double px = pixelArea(mask, frame_area_mm2);
  std::vector<ContactBlob> blobs;
  for (int i = 1; i < n; ++i) {
    const int a = stats.at<int>(i, cv::CC_STAT_AREA);
    if (a < min_pixels) continue;
    blobs.push_back({a * px,
                     {centroids.at<double>(i, 0), centroids.at<double>(i, 1)},
                     {stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                      stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT)}});
  }
  std::stable_sort(blobs.begin(), blobs.end(), [](const ContactBlob& a, const ContactBlob& b) { return a.area_mm2 > b.area_mm2; });
  return blobs;
}

std::vector<ContactBlob> thesisBlobs(const cv::Mat& frame, double threshold, double frame_area_mm2) {
  checkFrame(frame, frame_area_mm2);
  cv::Mat white;
  cv::threshold(redChannel(frame), white, threshold, 255, cv::THRESH_BINARY);
  return contactBlobs(white, frame_area_mm2);
}

AutoSegmenter::AutoSegmenter(AutoSegmentationOptions options) : options_(options) {
  if (options_.blur_kernel_px < 1 || options_.blur_kernel_px % 2 == 0) {
    throw InputError("blur_kernel_px", "must be odd and positive, got " + showValue(options_.blur_kernel_px));
  }
  if (options_.morphology_px < 1 || options_.morphology_px % 2 == 0) {
    throw InputError("morphology_px", "must be odd and positive, got " + showValue(options_.morphology_px));
  }
  kernel_ = cv::getStructuringElement(cv::MORPH_ELLIPSE, {options_.morphology_px, options_.morphology_px});
}

void AutoSegmenter::setBackground(const cv::Mat& frame) {
  checkFrame(frame, 1.0);
  redChannel(frame).convertTo(background_, CV_16S);
}

void AutoSegmenter::recordBlobs(int n, int scale, double pixel_area_mm2) {
  blobs_.clear();
  for (int i = 1; i < n; ++i) {
    const int a = stats_.at<int>(i, cv::CC_STAT_AREA);
    blobs_.push_back({double(a) * scale * scale * pixel_area_mm2,
                      {centroids_.at<double>(i, 0) * scale, centroids_.at<double>(i, 1) * scale},
                      {stats_.at<int>(i, cv::CC_STAT_LEFT) * scale, stats_.at<int>(i, cv::CC_STAT_TOP) * scale,
                       stats_.at<int>(i, cv::CC_STAT_WIDTH) * scale, stats_.at<int>(i, cv::CC_STAT_HEIGHT) * scale}});
  }
  std::stable_sort(blobs_.begin(), blobs_.end(), [](const ContactBlob& a, const ContactBlob& b) { return a.area_mm2 > b.area_mm2; });
}

AreaResult AutoSegmenter::segment(const cv::Mat& frame, double frame_area_mm2) {
  checkFrame(frame, frame_area_mm2);
  AreaResult r;
  blobs_.clear();
  const double frame_pixels = double(frame.rows) * frame.cols;
  const cv::Mat red = redChannel(frame);
  if (!background_.empty()) {
    if (background_.size() != red.size()) {
      throw InputError("background", "is " + std::to_string(background_.cols) + "x" + std::to_string(background_.rows) +
                                         ", frame is " + std::to_string(red.cols) + "x" + std::to_string(red.rows));
    }
    red.convertTo(red_, CV_16S);
    cv::subtract(red_, background_, red_);
    red_.convertTo(signal_, CV_8U);  // negative differences saturate to 0
  } else {
    signal_ = red;
  }
  const int k = options_.blur_kernel_px;
  // Coarse pass on a frame of at most ~320 columns: Otsu, contrast check, the largest
  // component's bounding box. The fine pass then works only around that box, so the cost
  // follows the contact, not the 1.3 MP frame.
  const int f = std::max(1, (signal_.cols + 319) / 320);
  cv::Mat coarse = signal_;
  if (f > 1) {
    cv::resize(signal_, small_, {signal_.cols / f, signal_.rows / f}, 0.0, 0.0, cv::INTER_AREA);
    coarse = small_;
  }
  cv::GaussianBlur(coarse, blurred_, {k, k}, 0.0);
  cv::threshold(blurred_, binary_, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  const double m1 = cv::mean(blurred_, binary_)[0];
  cv::bitwise_not(binary_, band_);
  const double m0 = cv::mean(blurred_, band_)[0];
  // A single class (a uniform frame: Otsu puts every pixel on one side) or two too close: no contact.
  const bool one_class = cv::countNonZero(binary_) == 0 || cv::countNonZero(band_) == 0;
  if (one_class || !(m1 - m0 >= options_.min_contrast)) {
    r.reason = "no contrast in the frame (uniform, or the background itself): no contact";
    return r;
  }
  int n = 0, best = 0, best_area = 0;
  cv::Rect roi(0, 0, signal_.cols, signal_.rows);
  if (f > 1) {  // small frames go straight to the fine pass on the whole frame
    cv::morphologyEx(binary_, binary_, cv::MORPH_OPEN, kernel_);
    n = cv::connectedComponentsWithStats(binary_, labels_, stats_, centroids_, 8, CV_32S);
    for (int i = 1; i < n; ++i) {
      const int a = stats_.at<int>(i, cv::CC_STAT_AREA);
      if (a > best_area) best_area = a, best = i;
    }
    recordBlobs(n, f, frame_area_mm2 / frame_pixels);
    if (best == 0) {
      r.reason = "no contact region after the opening";
      return r;
    }
    r.coverage = double(best_area) * f * f / frame_pixels;
    if (r.coverage > kMaxContactCoverage) {
      r.reason = kTooLarge;
      return r;
    }
    const int pad = 2 * k + options_.morphology_px + 8;
    roi = cv::Rect(stats_.at<int>(best, cv::CC_STAT_LEFT) * f - pad, stats_.at<int>(best, cv::CC_STAT_TOP) * f - pad,
                   (stats_.at<int>(best, cv::CC_STAT_WIDTH) + 1) * f + 2 * pad,
                   (stats_.at<int>(best, cv::CC_STAT_HEIGHT) + 1) * f + 2 * pad);
    roi &= cv::Rect(0, 0, signal_.cols, signal_.rows);
  }

  // Fine pass inside the box at full resolution.
  const cv::Mat sig = signal_(roi);
  cv::GaussianBlur(sig, blurred_, {k, k}, 0.0, 0.0, cv::BORDER_REPLICATE);
  r.threshold = cv::threshold(blurred_, binary_, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  cv::morphologyEx(binary_, binary_, cv::MORPH_OPEN, kernel_);
  cv::morphologyEx(binary_, binary_, cv::MORPH_CLOSE, kernel_);
  n = cv::connectedComponentsWithStats(binary_, labels_, stats_, centroids_, 8, CV_32S);
  best = 0, best_area = 0;  // fine pass
  for (int i = 1; i < n; ++i) {
    const int a = stats_.at<int>(i, cv::CC_STAT_AREA);
    if (a > best_area) best_area = a, best = i;
  }
  if (f == 1) recordBlobs(n, 1, frame_area_mm2 / frame_pixels);
  if (best == 0) {
    r.reason = "no contact region after the opening and closing";
    return r;
  }
  r.coverage = double(best_area) / frame_pixels;
  if (r.coverage > kMaxContactCoverage) {
    r.reason = kTooLarge;
    return r;
  }
  cv::compare(labels_, best, component_roi_, cv::CMP_EQ);
  component_.create(signal_.size(), CV_8U);
  component_.setTo(0);
  component_roi_.copyTo(component_(roi));
  r.found = true;
  double pixels = best_area;
  if (options_.subpixel) {
    // Band around the boundary wide enough to hold the blur's spread; inside it each pixel
    // counts the fraction (I - m0)/(m1 - m0), with m1 and m0 the local levels just inside
    // and just outside the band (they follow the LED vignetting).
    const int b = 2 * (k / 2) + 3;
    const cv::Mat band_kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {b, b});
    const cv::Mat ring_kernel = cv::getStructuringElement(cv::MORPH_RECT, {5, 5});
    cv::erode(component_roi_, inner_, band_kernel);
    cv::dilate(component_roi_, outer_, band_kernel);
    cv::subtract(outer_, inner_, band_);
    cv::Mat ring;
    cv::erode(inner_, ring, ring_kernel);
    cv::subtract(inner_, ring, ring);
    const double local1 = cv::countNonZero(ring) > 0 ? cv::mean(blurred_, ring)[0] : m1;
    cv::dilate(outer_, ring, ring_kernel);
    cv::subtract(ring, outer_, ring);
    const double local0 = cv::countNonZero(ring) > 0 ? cv::mean(blurred_, ring)[0] : m0;
    const double span = local1 - local0;
    if (span > options_.min_contrast * 0.5) {
      double fraction = 0.0;
      for (int y = 0; y < band_.rows; ++y) {
        const uchar* bm = band_.ptr<uchar>(y);
        const uchar* iv = blurred_.ptr<uchar>(y);
        for (int x = 0; x < band_.cols; ++x) {
          if (bm[x]) fraction += std::clamp((iv[x] - local0) / span, 0.0, 1.0);
        }
      }
      pixels = cv::countNonZero(inner_) + fraction;
    }
  }
  r.pixels = pixels;
  r.area_mm2 = pixels * pixelArea(frame, frame_area_mm2);
  return r;
}

}  // namespace bioaware::softness
