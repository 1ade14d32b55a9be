// Private to the library (not installed): the readers of the maps of a models/vsa/*.yaml file
// from an already parsed file. The public headers offer their path and text forms only
// (loadVsaExperiment, loadObserverConfig, ..., impedance/model_text.hpp); no caller outside
// src/ sees a yaml::Field.
#pragma once

#include <string>
#include <vector>

#include "bioaware/core/yaml.hpp"
#include "bioaware/impedance/combined_conditions.hpp"
#include "bioaware/impedance/evaluation.hpp"
#include "bioaware/impedance/impedance_observer.hpp"
#include "bioaware/impedance/regime.hpp"
#include "bioaware/impedance/regime_search.hpp"
#include "bioaware/impedance/simulator.hpp"
#include "bioaware/impedance/vsa_model.hpp"

namespace bioaware::impedance {

/// A whole models/vsa/*.yaml file (its blocks with loaders of their own are only marked known).
VsaExperiment readVsaExperiment(const yaml::Field& root);
/// The `model` map.
VsaModel readVsaModel(const yaml::Field& model);
/// A signal map: offset_Nm, sines [{amplitude_Nm, frequency_Hz, phase_rad}], sawtooth
/// {amplitude_Nm, period_s}, each optional.
TorqueSignal readTorqueSignal(const yaml::Field& f);
/// The `experiment` map. A motor torque is either a signal (all motion) or a map with
/// `motion` and/or `stiffness` signals.
SimulationConfig readSimulationConfig(const yaml::Field& experiment);
/// One observer configuration map (`observers.improved`, or a whole observer_default.yaml).
ImpedanceObserverConfig readObserverConfig(const yaml::Field& f, double sample_time_s);
/// `base` with the keys present in `f` in place of its own (regime.hpp's parseRegime).
ImpedanceRegime readRegime(const yaml::Field& f, const ImpedanceRegime& base, const std::string& name);
/// A grid map (`regime_search` or its `quick` map).
RegimeGrid readRegimeGrid(const yaml::Field& f, const ImpedanceRegime& base);
/// The `thesis_figure` map.
ThesisFigure readThesisFigure(const yaml::Field& f);
/// The `combined_conditions` map.
std::vector<CombinedStart> readCombinedGrid(const yaml::Field& f);

}  // namespace bioaware::impedance
