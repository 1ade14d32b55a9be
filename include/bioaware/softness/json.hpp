// The JSON of the softness module's results, as `bioaware softness area|synth|capture|init`
// print them: each key the name of the field it holds.
#pragma once

#include "bioaware/core/json.hpp"
#include "bioaware/softness/area_analysis.hpp"
#include "bioaware/softness/capture.hpp"
#include "bioaware/softness/synth_request.hpp"

namespace bioaware::softness {

/// {"area_mm2", "centroid_px": [x, y], "box_px": [left, top, width, height]}.
Json toJson(const ContactBlob& blob);
/// `softness area --json` ("reason" only when not found, "crown_mm" only with a crown,
/// "clamped_from" only when it was clamped; "chosen_blob" null for the thesis method).
Json toJson(const AreaAnalysis& analysis);
/// `softness synth --json`.
Json toJson(const SynthResult& result);
/// `softness capture --json` (`stopped` as `signal`).
Json toJson(const CaptureReport& report);
/// `softness init --json` ("clamped_from" only when clamped).
Json toJson(const FydInitialization& init);

}  // namespace bioaware::softness
