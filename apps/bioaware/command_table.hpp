// The top-level commands of the bioaware CLI and the library that implements each: the launcher
// (main.cpp) prints the overview from this table and loads a command's library only when run.
#pragma once

#include <span>
#include <string_view>

namespace bioaware::cli {

struct CommandEntry {
  std::string_view name;         ///< the first word: `bioaware <name> ...`
  std::string_view description;  ///< one line of `bioaware --help`
  std::string_view library;      ///< libbioaware_cli_<library>.so, which registers `name`
};

/// Every top-level command this build has, in the order `bioaware --help` lists them.
std::span<const CommandEntry> commandTable();

/// The entry called `name`, or nullptr.
const CommandEntry* findCommand(std::string_view name);

}  // namespace bioaware::cli
