// The exit statuses of the CLI (run.hpp): one place maps every outcome, for the launcher and
// every command's library.
#include "run.hpp"

#include <iostream>
#include <new>
#include <string>

#include "args.hpp"
#include "bioaware/core/error.hpp"

#ifndef BIOAWARE_VERSION
#define BIOAWARE_VERSION "0.0.0"
#endif

namespace bioaware::cli {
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
    for (const CLI::App* s : subs) {
      if (s->get_name() == word) next = s;
    }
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

void addTopLevelOptions(CLI::App& app, bool& verbose) {
  app.set_version_flag("--version", std::string("bioaware ") + BIOAWARE_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  app.add_flag("--verbose", verbose, "Also print the camera back-ends' (OpenCV, GStreamer) warnings on stderr");
}

int runApp(CLI::App& app, int argc, char** argv) {
  // Integers beyond 64 bits, negative unsigned values and reals beyond a double are refused
  // (CLI11 would saturate, wrap or take infinity).
  checkNumericOptions(app);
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
    // One line naming the option ("--subjects: beyond the 32-bit integer range ..."), not
    // CLI11's "Could not convert: --subjects = 4294967297" and its second line.
    std::cerr << "error: " << parseErrorMessage(e, app) << '\n';
    return 2;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    // A request larger than memory is the input's size, not a fault of the program: the
    // commands refuse sizes beyond their stated budgets before allocating; this is the net
    // under what no budget foresaw.
    std::cerr << "error: the request needs more memory than this machine can give; make it smaller\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << boundedText(e.what(), kMaxErrorMessage) << '\n';
    return 1;
  }
  return 0;
}

}  // namespace bioaware::cli
