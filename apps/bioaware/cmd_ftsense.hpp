// The parts of `bioaware ftsense` kept in their own files (cmd_ftsense_*.cpp).
#pragma once

#include <CLI/CLI.hpp>

namespace bioaware::cli {

void addFtsenseCalibration(CLI::App& ftsense);  ///< calibrate, evaluate, rig
void addFtsenseStream(CLI::App& ftsense);       ///< stream

}  // namespace bioaware::cli
