// The entry point of one command's library (libbioaware_cli_<name>.so), which the launcher
// loads when that command runs: only then are its dependencies (OpenCV, MuJoCo, Cyclone) loaded.
// BIOAWARE_CLI_REGISTER names the function that registers the command (commands.hpp).
#include "bioaware/core/stop.hpp"
#include "commands.hpp"
#include "run.hpp"
#ifdef BIOAWARE_CLI_WITH_SOFTNESS
#include "bioaware/softness/capture.hpp"
#endif

#ifndef BIOAWARE_CLI_REGISTER
#error "BIOAWARE_CLI_REGISTER must name the command's add function (CMakeLists.txt)"
#endif

extern "C" __attribute__((visibility("default"))) int bioaware_cli_main(int argc, char** argv) {
  // SIGINT/SIGTERM stop every long-running loop in order (core/stop.hpp: the loops hold a
  // StopListener and poll the flag); here, because with static module libraries the flag is
  // this library's own copy.
  bioaware::installStopSignalHandlers();
  CLI::App app{bioaware::cli::kAppDescription, "bioaware"};
  bool verbose = false;
  bioaware::cli::addTopLevelOptions(app, verbose);
#ifdef BIOAWARE_CLI_WITH_SOFTNESS
  app.parse_complete_callback([&verbose] { bioaware::softness::showVideoBackendWarnings(verbose); });
#endif
  bioaware::cli::BIOAWARE_CLI_REGISTER(app);
  return bioaware::cli::runApp(app, argc, argv);
}
