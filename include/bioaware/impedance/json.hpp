// The JSON of the impedance module's results, as `bioaware impedance ...` and `reproduce
// impedance` print them: each key the name of the field it holds (non-finite numbers null).
#pragma once

#include "bioaware/core/json.hpp"
#include "bioaware/impedance/observe.hpp"
#include "bioaware/impedance/regime_search.hpp"
#include "bioaware/impedance/simulate_experiment.hpp"

namespace bioaware::impedance {

/// {"stiffness_mre", "damping_mre", "inertia_mre"}.
Json toJson(const ImpedanceErrors& errors);
/// The errors and {"start_s", "scored_estimates"}.
Json toJson(const ObserveErrors& errors);
/// {"samples", "skipped_samples", "sample_time_s", "final": {stiffness, damping, inertia},
/// "warnings"[, "errors"]}: `impedance observe --json` (the series goes to the estimate CSV).
Json toJson(const ObserveResult& result);
/// The regime's settings with their units in the names; `tau_ext` as one line of text
/// ("0.5 N m at 0.7 Hz"), present only when the regime has one.
Json toJson(const ImpedanceRegime& regime);
/// A search cell: its regime's keys, the three observers' errors and the verdicts.
Json toJson(const RegimeCell& cell);
/// `impedance simulate --json` ("faults" only behind a plan).
Json toJson(const SimulateResult& result);
/// `impedance search-regime --json`: best and closest null when no cell qualifies.
Json toJson(const RegimeSearchSummary& summary);

}  // namespace bioaware::impedance
