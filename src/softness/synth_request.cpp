// `softness synth`: the spec checked whole, the frames rendered and written.
#include "bioaware/softness/synth_request.hpp"

#include "bioaware/softness/frame_file.hpp"

namespace bioaware::softness {

SynthResult writeSyntheticFrames(const SynthRequest& r) {
  checkSyntheticFrameSpec(r.spec);
  writeFrame(r.out, syntheticFrame(r.spec), "out");
  if (!r.background_out.empty()) writeFrame(r.background_out, syntheticBackground(r.spec), "background_out");
  return {r.out, r.spec.area_mm2, r.spec.frame_area_mm2, r.spec.width, r.spec.height};
}

}  // namespace bioaware::softness
