// bioaware: the command line. Subcommands live one per file (commands.hpp); this file
// maps every error to its exit status: bad input 2, internal failure 1.
#include <iostream>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/softness/capture.hpp"
#include "commands.hpp"

#ifndef BIOAWARE_VERSION
#define BIOAWARE_VERSION "0.0.0"
#endif
#ifndef BIOAWARE_WITH_SERVER  // CMake's BIOAWARE_SERVER
#define BIOAWARE_WITH_SERVER 1
#endif

namespace {

/// "bioaware foo", "bioaware softness foo": the first word that is no subcommand where one
/// is expected, with the valid ones ("unknown subcommand foo (valid: ...)"), or "" when the
/// command line names its subcommands (the parse error is then CLI11's own).
std::string unknownSubcommand(const CLI::App& app, int argc, char** argv) {
  const CLI::App* at = &app;
  std::string chain;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--verbose") continue;
    if (word.empty() || word[0] == '-') return "";  // an option: CLI11 knows what it takes
    const auto subs = at->get_subcommands([](const CLI::App*) { return true; });
    if (subs.empty()) return "";
    const CLI::App* next = nullptr;
    for (const CLI::App* s : subs) if (s->get_name() == word) next = s;
    if (!next) {
      std::string valid;
      for (const CLI::App* s : subs) valid += (valid.empty() ? "" : ", ") + s->get_name();
      return "unknown subcommand " + chain + word + " (valid: " + valid + ")";
    }
    chain += word + " ";
    at = next;
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  // SIGINT/SIGTERM stop every long-running loop in order (core/stop.hpp: the loops hold a
  // StopListener and poll the flag); a command that polls nothing ends at once as before.
  bioaware::installStopSignalHandlers();

  CLI::App app{"bioaware: bio-inspired robotic hands and haptics (A. Serio's thesis in C++)",
               "bioaware"};
  app.set_version_flag("--version", std::string("bioaware ") + BIOAWARE_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  bool verbose = false;
  app.add_flag("--verbose", verbose, "Also print the camera back-ends' (OpenCV, GStreamer) warnings on stderr");
  app.parse_complete_callback([&verbose] { bioaware::softness::showVideoBackendWarnings(verbose); });

  bioaware::cli::addReproduce(app);
  bioaware::cli::addKinematics(app);     // ch. 1
  bioaware::cli::addGrasp(app);          // ch. 1.5.2, ch. 2
  bioaware::cli::addImpedance(app);      // ch. 3
  bioaware::cli::addSoftness(app);       // ch. 4-5
  bioaware::cli::addPsychophysics(app);  // ch. 4.2-4.3
  bioaware::cli::addFtsense(app);        // ch. 6
#if BIOAWARE_WITH_SERVER
  bioaware::cli::addServe(app);          // ch. 4.1.4 (the dashboard)
#endif
  bioaware::cli::addBridge(app);         // the lab network (ROS 2 / DDS; says so when built without it)
  bioaware::cli::addDevices(app);        // the qbrobotics devices: simulate, probe

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (const std::string unknown = unknownSubcommand(app, argc, argv); !unknown.empty()) {
      std::cerr << "error: " << unknown << "\nRun with --help for more information.\n";
      return 2;
    }
    app.exit(e);  // prints CLI11's message on stderr
    return 2;
  } catch (const bioaware::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << bioaware::boundedText(e.what(), bioaware::kMaxErrorMessage) << '\n';
    return 1;
  }
  return 0;
}
