// The sections each module contributes to `bioaware reproduce`; listed in sections.cpp.
#pragma once

#include "bioaware/reproduce/report.hpp"

namespace bioaware::reproduce {

// One per module, defined in src/reproduce/<module>_section.cpp; listed in sections.cpp.
Section kinematicsSection();     ///< ch. 1 THE First Hand
Section graspSection();          ///< ch. 1.5.2, ch. 2 synergies
Section impedanceSection();      ///< ch. 3 VSA impedance observer
Section softnessSection();       ///< ch. 4-5 FYD, FYD-2
Section psychophysicsSection();  ///< ch. 4.2-4.3 experiments
Section ftsenseSection();        ///< ch. 6 sensorized object

}  // namespace bioaware::reproduce
