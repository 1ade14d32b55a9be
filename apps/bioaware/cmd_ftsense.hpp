// The parts of `bioaware ftsense` kept in their own files (cmd_ftsense_*.cpp).
#pragma once

#include <CLI/CLI.hpp>

#include "bioaware/core/json.hpp"
#include "bioaware/ftsense/contact.hpp"

namespace bioaware::cli {

/// {"contact":true,"point_m",..} or {"contact":false,"reason":..} (the contact CLI contract).
Json contactResultToJson(const ftsense::ContactResult& r);

void addFtsenseCalibration(CLI::App& ftsense);  ///< calibrate, evaluate, rig
void addFtsenseStream(CLI::App& ftsense);       ///< stream

}  // namespace bioaware::cli
