// bioaware: the command line. Subcommands live one per file (commands.hpp); this file
// maps every error to its exit status: bad input 2, internal failure 1.
#include <iostream>

#include "bioaware/core/error.hpp"
#include "commands.hpp"

#ifndef BIOAWARE_VERSION
#define BIOAWARE_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  CLI::App app{"bioaware: bio-inspired robotic hands and haptics (A. Serio's thesis in C++)",
               "bioaware"};
  app.set_version_flag("--version", std::string("bioaware ") + BIOAWARE_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  bioaware::cli::addReproduce(app);
  bioaware::cli::addKinematics(app);     // ch. 1
  bioaware::cli::addGrasp(app);          // ch. 1.5.2, ch. 2
  bioaware::cli::addImpedance(app);      // ch. 3
  bioaware::cli::addSoftness(app);       // ch. 4-5
  bioaware::cli::addPsychophysics(app);  // ch. 4.2-4.3
  bioaware::cli::addFtsense(app);        // ch. 6
  bioaware::cli::addServe(app);          // ch. 4.1.4 (the dashboard)
  bioaware::cli::addBridge(app);         // the lab network (ROS 2 / DDS)

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints CLI11's message on stderr
    return 2;
  } catch (const bioaware::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
