// The parts of `bioaware ftsense` kept in their own files (cmd_ftsense_*.cpp).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "bioaware/core/json.hpp"

namespace bioaware::cli {

/// `ftsense evaluate --calibration FTxxxxx.cal --gauges G.csv`: gauge voltages to wrenches.
struct AtiEvaluateOptions {
  std::string gauges;   ///< CSV with g1_V .. gN_V
  int bias_samples = 0; ///< subtract the mean of the first N samples (0: no bias)
  std::string out;      ///< CSV of the wrenches (fx_N .. tz_Nm), optional
};
/// {"calibration": {...}, "samples", "bias_V", "columns", "wrenches", "over_range"}.
Json evaluateAtiCalibration(const std::string& cal_path, const AtiEvaluateOptions& o);

void addFtsenseCalibration(CLI::App& ftsense);  ///< calibrate, evaluate, rig
void addFtsenseStream(CLI::App& ftsense);       ///< stream

}  // namespace bioaware::cli
