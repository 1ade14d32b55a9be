// Text for XML and HTML: the one escape the URDF/MJCF writers and the report's HTML share.
// Attribute values and element text alike (quotes escaped too).
#pragma once

#include <string>
#include <string_view>

namespace bioaware {

/// `s` with < > & " replaced by their entities, so it can stand in an element or a
/// double-quoted attribute of XML or HTML.
std::string escapeMarkup(std::string_view s);

}  // namespace bioaware
