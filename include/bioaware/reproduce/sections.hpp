// The sections each module contributes to `bioaware reproduce`; listed in sections.cpp.
#pragma once

#include "bioaware/reproduce/report.hpp"

namespace bioaware::reproduce {

Section kinematicsSection();
Section graspSection();


}  // namespace bioaware::reproduce
