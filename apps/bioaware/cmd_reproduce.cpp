// `bioaware reproduce [SECTION...] [--out DIR] [--quick] [--json]`: re-runs the thesis's
// experiments in simulation and writes DIR/results.json and DIR/index.html.
#include <iostream>

#include "bioaware/reproduce/report.hpp"
#include "args.hpp"
#include "commands.hpp"

namespace bioaware::cli {

void addReproduce(CLI::App& app) {
  auto opts = std::make_shared<reproduce::RunOptions>();
  auto json = std::make_shared<bool>(false);
  std::string names;
  for (const auto& s : reproduce::sections()) names += "\n  " + s.name + ": " + s.summary;
  auto* cmd = app.add_subcommand(
      "reproduce", "Re-run the thesis's experiments in simulation; writes a report.\nSections:" + names);
  cmd->add_option("sections", opts->only, "Sections to run (default: all)");
  cmd->add_option("--out", opts->out_dir, "Report folder")->capture_default_str();
  cmd->add_flag("--quick", opts->quick, "Small, fast version of every experiment");
  cmd->add_option("--threads", opts->threads, "Sections run at once, 1..64 (default 0: one per core)")
      ->check(CLI::Range(0u, 64u));
  cmd->add_flag("--json", *json, "Print the results object on stdout");
  cmd->callback([opts, json] {
    // The library names its fields; the command line its SECTION arguments and --out.
    const Json results = asOption("SECTION", "only", [&] {
      return asOption("--out", "out_dir", [&] { return reproduce::run(*opts, std::cerr); });
    });
    if (*json) {
      emit(results, true);
    } else {
      for (const auto& f : results["figures"]) {
        std::cout << f["id"].get<std::string>() << "  " << f["description"].get<std::string>()
                  << ": ours " << f["ours"].dump() << " " << f["unit"].get<std::string>()
                  << ", thesis " << f["thesis"].dump() << "  (" << f["verdict"].get<std::string>()
                  << ")\n";
      }
      std::cout << "report: " << opts->out_dir << "/index.html\n";
    }
  });
}

}  // namespace bioaware::cli
