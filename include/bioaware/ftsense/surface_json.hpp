// The surface SPEC of the CLI and the stream command, read from JSON with every field
// checked: {"type":"ellipsoid"|"sphere"|"cylinder"|"plane"|"superquadric", ...}.
#pragma once

#include <string>

#include "bioaware/core/json.hpp"
#include "bioaware/ftsense/surface.hpp"

namespace bioaware::ftsense {

/// Reads a SPEC (metres, sensor frame). Every type also accepts "center_m" [3] and
/// "rotation" [[3x3]] (orthonormal, det +1) placing the shape's own frame in the sensor frame.
///   ellipsoid:    "A" [[3x3]] invertible, "R" (or "R_m") > 0    r^T A^T A r = R^2
///   sphere:       "radius_m" > 0
///   cylinder:     "radius_m" > 0, "axis" [3] non-zero (normalised)
///   plane:        "normal" [3] non-zero (normalised, outward), "offset_m" d: n.x = d
///   superquadric: "semi_axes_m" [3] > 0, "e1", "e2" in (0, 2)
/// Throws InputError naming the field (path + ".radius_m", ...) and the value.
Surface surfaceFromJson(const Json& spec, const std::string& path);

/// The SPEC of a surface (for reports and round trips).
Json surfaceToJson(const Surface& surface);

}  // namespace bioaware::ftsense
