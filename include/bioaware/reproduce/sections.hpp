// The sections each module contributes to `bioaware reproduce`; listed in sections.cpp.
#pragma once

#include "bioaware/reproduce/report.hpp"

namespace bioaware::reproduce {

Section kinematicsSection();

Section psychophysicsSection();  ///< ch. 4.2-4.3 (psychophysics_section.cpp)
Section ftsenseSection();  ///< src/reproduce/ftsense_section.cpp (thesis ch. 6)
Section impedanceSection();  ///< thesis ch. 3 (src/reproduce/impedance_section.cpp)
Section softnessSection();  // ch. 4-5 FYD, FYD-2 (src/reproduce/softness_section.cpp)

}  // namespace bioaware::reproduce
