// The subcommands of the bioaware CLI: one file each, registered on the app by main.cpp.
// Every subcommand takes --json and then prints exactly one JSON object on stdout.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "bioaware/core/json.hpp"

namespace bioaware::cli {

/// Prints `result`: the JSON object when `json`, else a readable rendering of it.
void emit(const Json& result, bool json);

void addReproduce(CLI::App& app);
void addKinematics(CLI::App& app);
void addGrasp(CLI::App& app);

}  // namespace bioaware::cli
