// Capture loop: timestamps around every read, automatic segmentation of every frame.
#include "bioaware/softness/capture.hpp"

#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <opencv2/core/utils/logger.hpp>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"

namespace bioaware::softness {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

bool isIndex(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace

namespace {
std::atomic<bool> g_backend_warnings{false};
}  // namespace

void showVideoBackendWarnings(bool shown) { g_backend_warnings.store(shown); }

FrameSource::FrameSource(const std::string& source, int width, int height) : source_(source) {
  cv::utils::logging::setLogLevel(g_backend_warnings.load() ? cv::utils::logging::LOG_LEVEL_WARNING
                                                            : cv::utils::logging::LOG_LEVEL_ERROR);
  const bool ok = isIndex(source) ? capture_.open(std::stoi(source), cv::CAP_ANY) : capture_.open(source, cv::CAP_ANY);
  if (!ok || !capture_.isOpened()) throw InputError("source", "OpenCV cannot open " + showValue(source));
  if (width > 0) capture_.set(cv::CAP_PROP_FRAME_WIDTH, width);
  if (height > 0) capture_.set(cv::CAP_PROP_FRAME_HEIGHT, height);
}

bool FrameSource::read(cv::Mat& frame) { return capture_.read(frame) && !frame.empty(); }

std::string FrameSource::backend() const {
  try {
    return capture_.getBackendName();
  } catch (const cv::Exception&) {
    return "unknown";
  }
}

CaptureReport captureAreas(FrameSource& source, int max_frames, double frame_area_mm2, bool background_first) {
  if (max_frames < 1) throw InputError("frames", "must be >= 1, got " + showValue(max_frames));
  if (!(frame_area_mm2 > 0.0)) throw InputError("frame_area_mm2", "must be > 0, got " + showValue(frame_area_mm2));
  CaptureReport rep;
  rep.backend = source.backend();
  AutoSegmenter seg;
  cv::Mat frame;
  std::vector<double> periods;
  Clock::time_point last{};
  double lat_sum = 0.0, seg_sum = 0.0;
  int segmented = 0;
  for (int i = 0; i < max_frames; ++i) {
    if (stopRequested()) {
      rep.stopped = true;
      break;
    }
    const auto t0 = Clock::now();
    if (!source.read(frame)) break;
    const auto t1 = Clock::now();
    const double latency = seconds(t1 - t0);
    lat_sum += latency;
    rep.read_latency_max_s = std::max(rep.read_latency_max_s, latency);
    if (rep.frames > 0) periods.push_back(seconds(t1 - last));
    last = t1;
    ++rep.frames;
    rep.width = frame.cols, rep.height = frame.rows;
    if (frame.depth() != CV_8U) throw InputError("source", "frames must be 8-bit, got type " + showValue(frame.type()));
    if (rep.frames == 1 && background_first) {
      seg.setBackground(frame);
      rep.area_mm2.push_back(0.0);
      continue;
    }
    const auto s0 = Clock::now();
    rep.area_mm2.push_back(seg.segment(frame, frame_area_mm2).area_mm2);
    seg_sum += seconds(Clock::now() - s0);
    ++segmented;
  }
  if (rep.frames == 0 && !rep.stopped) throw InputError("source", "no frame could be read from " + showValue(source.source()));
  if (rep.frames == 0) return rep;  // stopped before the first frame
  rep.read_latency_mean_s = lat_sum / rep.frames;
  rep.segmentation_mean_s = segmented > 0 ? seg_sum / segmented : 0.0;
  if (!periods.empty()) {
    double m = 0.0;
    for (double p : periods) m += p;
    m /= double(periods.size());
    double v = 0.0;
    for (double p : periods) v += (p - m) * (p - m);
    rep.frame_period_mean_s = m;
    rep.frame_period_std_s = std::sqrt(v / double(periods.size()));
  }
  return rep;
}

CaptureReport capture(const CaptureRequest& r) {
  if (r.frames < 1) throw InputError("frames", "must be >= 1, got " + showValue(r.frames));
  for (const auto& [field, v] : {std::pair{"width", r.width}, std::pair{"height", r.height}}) {
    if (v < 0 || v > kMaxCaptureSide_px) {
      throw InputError(field, "must be in 0.." + std::to_string(kMaxCaptureSide_px) + " px (0: the camera's own), got " +
                                  showValue(v));
    }
  }
  if (!(r.frame_area_mm2 > 0.0) || !std::isfinite(r.frame_area_mm2)) {
    throw InputError("frame_area_mm2", "must be > 0 mm^2 and finite, got " + showValue(r.frame_area_mm2));
  }
  FrameSource src(r.source, r.width, r.height);
  CaptureReport rep = captureAreas(src, r.frames, r.frame_area_mm2, r.background_first);
  rep.source = r.source;
  rep.signal = rep.stopped ? stopSignal() : 0;
  return rep;
}

}  // namespace bioaware::softness
