// The sections each module contributes to `bioaware reproduce`; listed in sections.cpp.
#pragma once

#include "bioaware/reproduce/report.hpp"

namespace bioaware::reproduce {

Section softnessSection();  // ch. 4-5 FYD, FYD-2 (src/reproduce/softness_section.cpp)

}  // namespace bioaware::reproduce
