// Contact-area segmentation speed at the FYD (320x240) and FYD-2 (1280x1024) resolutions and
// around them (160x120 to 2560x2048: the cost against frame size).
// Ours: the automatic method (OpenCV: background subtraction, blur, Otsu, morphology, largest
// component, sub-pixel boundary). Peer: the thesis's fixed red-channel threshold (4.1) counted
// with a plain per-pixel loop. Also the thesis's method itself, OpenCV vs the per-pixel loop.
#include <memory>
#include <utility>

#include "bioaware/softness/contact_area.hpp"
#include "bioaware/softness/synthetic_frame.hpp"
#include "paired.hpp"

namespace bioaware::bench {
namespace {

using namespace bioaware::softness;

struct Frames {
  cv::Mat frame, background;
  double frame_area;
};

std::shared_ptr<Frames> makeFrames(int w, int h) {
  SyntheticFrameSpec s;
  s.width = w, s.height = h, s.area_mm2 = 200.0, s.frame_area_mm2 = 1600.0;
  auto f = std::make_shared<Frames>();
  f->frame = syntheticFrame(s);
  f->background = syntheticBackground(s);
  f->frame_area = s.frame_area_mm2;
  return f;
}

void fps(benchmark::State& state) {
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void addResolution(int w, int h) {
  const std::string res = std::to_string(w) + "x" + std::to_string(h);
  auto frames = makeFrames(w, h);
  auto seg = std::make_shared<AutoSegmenter>();
  seg->setBackground(frames->background);
  auto naive = [frames](benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(segmentThesisNaive(frames->frame, 110.0, frames->frame_area));
    fps(state);
  };
  add({"softness/area_" + res, "thesis threshold (4.1), per-pixel loop",
       [frames, seg](benchmark::State& state) {
         for (auto _ : state) benchmark::DoNotOptimize(seg->segment(frames->frame, frames->frame_area));
         fps(state);
       },
       naive, {}});
  add({"softness/thesis_threshold_" + res, "thesis threshold (4.1), per-pixel loop",
       [frames](benchmark::State& state) {
         for (auto _ : state) benchmark::DoNotOptimize(segmentThesis(frames->frame, 110.0, frames->frame_area));
         fps(state);
       },
       naive, {}});
}

}  // namespace

void registerSoftness() {
  // The FYD's and the FYD-2's cameras, and around them for the cost against frame size
  // (docs/performance.md).
  const std::pair<int, int> sizes[] = {{160, 120}, {320, 240}, {640, 480}, {1280, 1024}, {2560, 2048}};
  for (const auto& [w, h] : sizes) addResolution(w, h);
}

}  // namespace bioaware::bench
