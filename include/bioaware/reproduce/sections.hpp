// The sections each module contributes to `bioaware reproduce`; listed in sections.cpp.
#pragma once

#include "bioaware/reproduce/report.hpp"

namespace bioaware::reproduce {

Section impedanceSection();  ///< thesis ch. 3 (src/reproduce/impedance_section.cpp)

}  // namespace bioaware::reproduce
