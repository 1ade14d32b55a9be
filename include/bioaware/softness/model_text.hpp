// The softness display models read from YAML text instead of a path (fuzz targets, tests):
// the same checks and messages as loadFydModel and loadFyd2Model.
#pragma once

#include <string>

#include "bioaware/softness/fyd.hpp"
#include "bioaware/softness/fyd2_model.hpp"

namespace bioaware::softness {

/// loadFydModel from YAML text; `source` names it in messages.
FydModel parseFydModel(const std::string& yaml_text, const std::string& source);
/// loadFyd2Model from YAML text.
Fyd2Model parseFyd2Model(const std::string& yaml_text, const std::string& source);

}  // namespace bioaware::softness
