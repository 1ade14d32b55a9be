// Fuzz target: camera frames given to the contact-area segmentation (softness::segmentThesis,
// segmentThesisNaive, AutoSegmenter). Bytes: width-1, height-1 (1..64 px), channels (1 or 3),
// threshold, background flag, then pixels (zero-padded; a background frame follows when flagged).
#include <algorithm>

#include "bioaware/softness/contact_area.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

namespace {
cv::Mat frameFrom(const std::uint8_t*& p, const std::uint8_t* end, int w, int h, int type) {
  cv::Mat m(h, w, type, cv::Scalar::all(0));
  const std::size_t n = m.total() * m.elemSize();
  const std::size_t take = std::min<std::size_t>(n, static_cast<std::size_t>(end - p));
  std::copy(p, p + take, m.data);
  p += take;
  return m;
}

void checkArea(const softness::AreaResult& r, double pixels_max, const char* what) {
  fuzz::requireFinite(r.area_mm2, what);
  fuzz::requireFinite(r.pixels, what);
  fuzz::require(r.area_mm2 >= 0.0 && r.pixels >= 0.0 && r.pixels <= pixels_max + 1e-9, std::string(what) + " in range");
  fuzz::require(r.found || r.area_mm2 == 0.0, std::string(what) + ": no contact means area 0");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 5) return 0;
  const int w = 1 + data[0] % 64, h = 1 + data[1] % 64;
  const int type = data[2] % 2 ? CV_8UC3 : CV_8UC1;
  const double threshold = data[3];
  const bool with_background = data[4] % 2;
  const std::uint8_t* p = data + 5;
  const std::uint8_t* end = data + size;
  const cv::Mat frame = frameFrom(p, end, w, h, type);
  const double area_mm2 = 100.0, pixels_max = double(w) * h;
  fuzz::guard("contact_area", [&] {
    const auto a = softness::segmentThesis(frame, threshold, area_mm2);
    const auto b = softness::segmentThesisNaive(frame, threshold, area_mm2);
    checkArea(a, pixels_max, "thesis area");
    fuzz::require(a.pixels == b.pixels, "thesis == naive pixel count");
    softness::AutoSegmenter seg;
    if (with_background) seg.setBackground(frameFrom(p, end, w, h, type));
    checkArea(seg.segment(frame, area_mm2), pixels_max, "automatic area");
    checkArea(seg.segment(frame, area_mm2), pixels_max, "automatic area (workspaces reused)");
  });
  return 0;
}
