// `bioaware grasp analyze|optimal --json < request.json`: the quasi-static grasp analysis
// with synergies and the optimal compliant grasp (contract in docs/grasp.md).
#include <iostream>
#include <iterator>

#include "bioaware/grasp/request.hpp"
#include "commands.hpp"

namespace bioaware::cli {

namespace {
Json readRequest() {
  const std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  return json::parse(text, "request (stdin)");
}
}  // namespace

void addGrasp(CLI::App& app) {
  auto* grasp = app.add_subcommand("grasp", "Grasp analysis with soft/adaptive synergies; optimal compliant grasp");
  grasp->require_subcommand(1);
  auto json = std::make_shared<bool>(false);
  auto* analyze = grasp->add_subcommand("analyze", "Quasi-static analysis (2.6)-(2.8) of a request read from stdin");
  analyze->add_flag("--json", *json, "Print one JSON object on stdout");
  analyze->callback([json] { emit(grasp::analyzeGrasp(readRequest()), *json); });
  auto* optimal = grasp->add_subcommand("optimal", "Optimal compliant grasp (1.27)-(1.35) of a request read from stdin");
  optimal->add_flag("--json", *json, "Print one JSON object on stdout");
  optimal->callback([json] { emit(grasp::optimalGrasp(readRequest()), *json); });
}

}  // namespace bioaware::cli
