// The subcommands of the bioaware CLI: one file each, registered on the app by main.cpp.
// Every subcommand takes --json and then prints exactly one JSON object on stdout.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "bioaware/core/json.hpp"

namespace bioaware::cli {

/// Prints `result`: the JSON object on one line when `json`, else summarize(result).
void emit(const Json& result, bool json);
/// A short human-readable rendering: "key: value" per scalar, vectors of up to 8 numbers
/// inline (longer ones by their count and range), matrices up to 3 x 3 inline (larger by
/// their size), lists of objects an entry a line; at most 60 lines.
std::string summarize(const Json& result);

void addReproduce(CLI::App& app);      // cmd_reproduce.cpp
void addKinematics(CLI::App& app);     // cmd_kinematics.cpp
void addGrasp(CLI::App& app);          // cmd_grasp.cpp
void addGraspBatch(CLI::App& grasp);   // cmd_grasp_batch.cpp: grasp batch
void addImpedance(CLI::App& app);      // cmd_impedance.cpp
void addSoftness(CLI::App& app);       // cmd_softness.cpp
void addPsychophysics(CLI::App& app);  // cmd_psychophysics.cpp
void addPsychophysicsFit(CLI::App& psychophysics);  // cmd_psychophysics_fit.cpp: fit, ci
void addFtsense(CLI::App& app);        // cmd_ftsense*.cpp
void addServe(CLI::App& app);          // cmd_serve.cpp
void addBridge(CLI::App& app);         // cmd_bridge.cpp
void addDevices(CLI::App& app);        // cmd_devices.cpp: devices simulate, devices probe

}  // namespace bioaware::cli
