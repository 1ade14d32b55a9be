// bioaware: the command line's launcher. It answers --help and --version itself and hands any
// other command to that command's library, loaded only then (command_table.hpp), so that
// `bioaware --version` or `kinematics fk` never load OpenCV, MuJoCo or Cyclone DDS.
#include <dlfcn.h>
#include <unistd.h>

#include <iostream>
#include <string>
#include <vector>

#include "command_table.hpp"
#include "run.hpp"

#ifndef BIOAWARE_CLI_LIBRARY_DIR  // the command libraries' folder, relative to the executable's
#define BIOAWARE_CLI_LIBRARY_DIR "../lib/bioaware/cli"
#endif

namespace {

/// The folder of this executable (/proc/self/exe, symbolic links resolved).
std::string executableDir() {
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return ".";
  const std::string path(buf.data(), static_cast<std::size_t>(n));
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

/// The command word of argv: the first argument after the top-level --verbose that is no
/// option, or "" when an option (--help, --version, a mistake) comes first.
std::string commandWord(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--verbose") continue;
    if (word.empty() || word[0] == '-') return "";
    return word;
  }
  return "";
}

int runCommandLibrary(const bioaware::cli::CommandEntry& command, int argc, char** argv) {
  const std::string path = executableDir() + "/" BIOAWARE_CLI_LIBRARY_DIR "/libbioaware_cli_" +
                           std::string(command.library) + ".so";
  void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library) {
    std::cerr << "internal error: the library of `bioaware " << command.name << "` cannot be loaded: " << dlerror()
              << '\n';
    return 1;
  }
  using Main = int (*)(int, char**);
  auto entry = reinterpret_cast<Main>(dlsym(library, "bioaware_cli_main"));
  if (!entry) {
    std::cerr << "internal error: " << path << " has no bioaware_cli_main\n";
    return 1;
  }
  return entry(argc, argv);  // the library stays loaded until exit: its statics outlive the call
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto* command = bioaware::cli::findCommand(commandWord(argc, argv))) {
    return runCommandLibrary(*command, argc, argv);
  }
  // No known command: the overview, the version, or the error CLI11 gives for what was typed.
  CLI::App app{bioaware::cli::kAppDescription, "bioaware"};
  bool verbose = false;
  bioaware::cli::addTopLevelOptions(app, verbose);
  for (const auto& c : bioaware::cli::commandTable()) app.add_subcommand(std::string(c.name), std::string(c.description));
  app.footer("Run `bioaware COMMAND --help` for a command's subcommands and options.");
  return bioaware::cli::runApp(app, argc, argv);
}
