// The JSON contract of `bioaware ftsense contact`: {"surface": SPEC, "min_force_N"?: F,
// "wrenches": [[fx,fy,fz,mx,my,mz], ...]} in, {"results": [...]} out (docs/ftsense.md).
#pragma once

#include "bioaware/core/json.hpp"
#include "bioaware/ftsense/contact.hpp"

namespace bioaware::ftsense {

/// {"contact":true,"point_m",...} or {"contact":false,"reason":...}.
Json contactResultToJson(const ContactResult& r);

/// Reads the request (every key checked: an unknown one is refused with the closest known
/// key suggested) and detects the contact of each wrench. Throws InputError naming the field.
Json contactRequest(const Json& request);

}  // namespace bioaware::ftsense
