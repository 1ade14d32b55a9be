// `bioaware grasp analyze|optimal --json < request.json`: the quasi-static grasp analysis
// with synergies and the optimal compliant grasp (contract in docs/grasp.md).
#include <iostream>
#include <iterator>

#include "bioaware/core/error.hpp"
#include "bioaware/grasp/request.hpp"
#include "bioaware/grasp/softhand_experiment.hpp"
#include "args.hpp"
#include "commands.hpp"

namespace bioaware::cli {

namespace {
Json readRequest() {
  const std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  return json::parse(text, "request (stdin)");
}

struct SoftHandOptions {
  std::string hand = "pisa_iit_softhand";
  std::string object = "all";
  double closure_percent = 100;
  double duration_s = 20;
};

Json softHand(const SoftHandOptions& o) {
  const grasp::SoftHandModel m = grasp::loadSoftHand(modelFile(o.hand, "--hand"));
  if (o.object != "all" && o.object != "cylinder" && o.object != "disk") {
    throw InputError("--object", "expected cylinder, disk or all, got '" + o.object + "'");
  }
  Json objects = Json::object();
  for (const std::string name : {"cylinder", "disk"}) {
    if (o.object != "all" && o.object != name) continue;
    const grasp::CylinderObject obj = name == "cylinder" ? grasp::thesisCylinder(m) : grasp::thesisDisk(m);
    Json t = grasp::softHandTrialJson(m, grasp::runSoftHandTrial(m, obj, o.closure_percent, o.duration_s));
    t["object"] = {{"name", obj.name}, {"radius_m", obj.radius_m}, {"height_m", obj.height_m},
                   {"center_m", toJson(obj.center)}, {"axis", toJson(obj.axis)}};
    objects[name] = t;
  }
  return {{"hand", m.hand.name},
          {"joints", m.joints()},
          {"R_m_per_rad", toJson(m.R.transpose())},
          {"Ka_Nm_per_rad", toJson(m.ka)},
          {"full_closure_tension_N", m.full_closure_tension_N},
          {"full_closure_tendon_m", m.full_closure_tendon_m},
          {"stall_tension_N", m.motor.stallOutputTorque() / m.spool_radius_m},
          {"objects", objects},
          {"thesis", {{"grip_force_N", {25, 28}}, {"holding_torque_Nm", {3, 3.5}}}}};
}
}  // namespace

void addGrasp(CLI::App& app) {
  auto* grasp = app.add_subcommand("grasp", "Grasp analysis with soft/adaptive synergies; optimal compliant grasp");
  grasp->require_subcommand(1);
  addGraspBatch(*grasp);
  auto json = std::make_shared<bool>(false);
  auto* analyze = grasp->add_subcommand("analyze", "Quasi-static analysis (2.6)-(2.8) of a request read from stdin");
  analyze->add_flag("--json", *json, "Print one JSON object on stdout");
  analyze->callback([json] { emit(grasp::analyzeGrasp(readRequest()), *json); });
  auto* optimal = grasp->add_subcommand("optimal", "Optimal compliant grasp (1.27)-(1.35) of a request read from stdin");
  optimal->add_flag("--json", *json, "Print one JSON object on stdout");
  optimal->callback([json] { emit(grasp::optimalGrasp(readRequest()), *json); });
  auto opts = std::make_shared<SoftHandOptions>();
  auto* soft = grasp->add_subcommand("softhand", "PISA/IIT SoftHand (ch. 2.3): closure controller and grasps of the thesis's cylinder and disk");
  soft->add_flag("--json", *json, "Print one JSON object on stdout");
  soft->add_option("--hand", opts->hand, "SoftHand model YAML")->capture_default_str();
  soft->add_option("--object", opts->object, "cylinder, disk or all")->capture_default_str();
  soft->add_option("--closure", opts->closure_percent, "commanded closure, 0-100 %")->capture_default_str();
  soft->add_option("--duration", opts->duration_s, "simulated time of the closure loop, s")->capture_default_str();
  soft->callback([json, opts] { emit(softHand(*opts), *json); });
}

}  // namespace bioaware::cli
