// The F/T sensing model files read from YAML text instead of a path (fuzz targets, tests,
// requests): the same checks and messages as loadSensorModel, loadNano17Model, loadCalibration.
#pragma once

#include <string>

#include "bioaware/ftsense/calibration.hpp"
#include "bioaware/ftsense/sensor_model.hpp"

namespace bioaware::ftsense {

/// loadSensorModel from YAML text; `source` names it in messages.
SensorModel parseSensorModel(const std::string& yaml_text, const std::string& source);
/// loadNano17Model from YAML text.
Nano17Model parseNano17Model(const std::string& yaml_text, const std::string& source);
/// loadCalibration from YAML text.
Calibration parseCalibration(const std::string& yaml_text, const std::string& source);

}  // namespace bioaware::ftsense
