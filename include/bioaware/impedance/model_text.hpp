// The impedance models read from YAML text instead of a path (fuzz targets, tests, requests):
// the same checks and messages as the path forms. parseVsaExperiment takes a whole
// models/vsa/*.yaml file; the others the text of one of its maps, as their path forms read it
// from the file (`model`, `experiment`, a `regimes` entry, `regime_search`, ...).
#pragma once

#include <string>
#include <vector>

#include "bioaware/impedance/combined_conditions.hpp"
#include "bioaware/impedance/evaluation.hpp"
#include "bioaware/impedance/impedance_observer.hpp"
#include "bioaware/impedance/regime.hpp"
#include "bioaware/impedance/regime_search.hpp"
#include "bioaware/impedance/simulator.hpp"
#include "bioaware/impedance/vsa_model.hpp"

namespace bioaware::impedance {

/// loadVsaExperiment from the text of a whole models/vsa/*.yaml file; `source` names it in messages.
VsaExperiment parseVsaExperiment(const std::string& yaml_text, const std::string& source);
/// A `model` map (loadVsaModel).
VsaModel parseVsaModel(const std::string& yaml_text, const std::string& source);
/// An `experiment` map (loadSimulationConfig).
SimulationConfig parseSimulationConfig(const std::string& yaml_text, const std::string& source);
/// An observer configuration (loadObserverConfig): every key one it knows.
ImpedanceObserverConfig parseObserverConfig(const std::string& yaml_text, const std::string& source,
                                            double sample_time_s);
/// A regime map (an entry of `regimes`, regimeFromFile): `base` with the keys present in place
/// of its own, named `name`.
ImpedanceRegime parseRegime(const std::string& yaml_text, const std::string& source, const ImpedanceRegime& base,
                            const std::string& name);
/// A grid map (`regime_search` or its `quick` map, loadRegimeGrid).
RegimeGrid parseRegimeGrid(const std::string& yaml_text, const std::string& source, const ImpedanceRegime& base);
/// A `thesis_figure` map (loadThesisFigure).
ThesisFigure parseThesisFigure(const std::string& yaml_text, const std::string& source);
/// A `combined_conditions` map (loadCombinedGrid).
std::vector<CombinedStart> parseCombinedGrid(const std::string& yaml_text, const std::string& source);

}  // namespace bioaware::impedance
