// JSON views of the impedance regimes and errors, shared by `reproduce impedance` and
// `impedance search-regime` (the boundary: the impedance module itself knows no JSON).
#pragma once

#include "bioaware/core/json.hpp"
#include "bioaware/impedance/regime_search.hpp"

namespace bioaware::reproduce {

/// {"stiffness_mre", "damping_mre", "inertia_mre"} (null for a non-finite value).
Json errorsToJson(const impedance::ImpedanceErrors& errors);
/// The regime's settings with their units in the names (the report's regime parameters).
Json regimeToJson(const impedance::ImpedanceRegime& regime);
/// A search cell: its regime, the three observers' errors and the verdicts.
Json regimeCellToJson(const impedance::RegimeCell& cell);

}  // namespace bioaware::reproduce
