// What every face of the CLI shares, the launcher and each command's library alike: the
// top-level options and the mapping of every outcome to an exit status (bad input 2, internal 1).
#pragma once

#include <CLI/CLI.hpp>

namespace bioaware::cli {

/// The top-level description of `bioaware --help`.
inline constexpr const char* kAppDescription =
    "bioaware: bio-inspired robotic hands and haptics (A. Serio's thesis in C++)";

/// --version and --verbose on the top-level app; `verbose` receives --verbose.
void addTopLevelOptions(CLI::App& app, bool& verbose);

/// Parses argv with `app` and runs the chosen subcommand's callback. Returns the exit status:
/// 0, 2 for a parse error, an InputError (printed as "error: <field>: <problem>") or a request
/// beyond memory (std::bad_alloc), 1 for any other exception ("internal error: ..."). Help and
/// version print and return 0.
int runApp(CLI::App& app, int argc, char** argv);

}  // namespace bioaware::cli
