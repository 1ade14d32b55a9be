// The JSON contract of `bioaware grasp analyze|optimal` (docs/grasp.md): checked request
// reading (every error names the field) and the result objects.
#pragma once

#include <string>

#include "bioaware/core/json.hpp"

namespace bioaware::grasp {

/// `grasp analyze`: the quasi-static analysis (2.6)–(2.8) of a hand-model grasp under soft
/// or adaptive synergies, with internal forces, stiffness, manipulability and quality.
/// `hand` paths are tried as given, then under the source tree. Throws InputError.
Json analyzeGrasp(const Json& request);

/// `grasp optimal`: the optimal compliant grasp (1.27)–(1.35) of a hand-model grasp.
Json optimalGrasp(const Json& request);

}  // namespace bioaware::grasp
