// `softness synth` as one typed call: a synthetic fabric frame with a contact of known area
// (and optionally the same scene without it) checked, rendered and written as image files.
#pragma once

#include <string>

#include "bioaware/softness/synthetic_frame.hpp"

namespace bioaware::softness {

struct SynthRequest {
  SyntheticFrameSpec spec;     ///< checked whole (checkSyntheticFrameSpec) before anything is rendered
  std::string out;             ///< the frame's image file (its extension names the format)
  std::string background_out;  ///< the frame without contact ("" : none)
};

/// What `softness synth --json` prints (the JSON keys are these fields' names).
struct SynthResult {
  std::string out;
  double area_mm2 = 0.0, frame_area_mm2 = 0.0;
  int width = 0, height = 0;  ///< px
};

/// Throws InputError naming the field: checkSyntheticFrameSpec's (width, area_mm2, ...), "out"
/// or "background_out" (writeFrame's: no writer for the extension, an unwritable path).
SynthResult writeSyntheticFrames(const SynthRequest& request);

}  // namespace bioaware::softness
