// The JSON of a tracking session's result, as `softness track --json` prints it: each key the
// name of the field it holds, the other mode's fields absent.
#pragma once

#include "bioaware/core/json.hpp"
#include "bioaware/runtime/fyd2_track.hpp"

namespace bioaware::runtime {

Json toJson(const TrackResult& result);

}  // namespace bioaware::runtime
