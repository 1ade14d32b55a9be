// `bioaware grasp analyze|optimal --json < request.json`: the quasi-static grasp analysis
// with synergies and the optimal compliant grasp (contract in docs/grasp.md).
#include <iostream>
#include <iterator>
#include <optional>

#include "bioaware/core/error.hpp"
#include "bioaware/grasp/request.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/grasp/softhand_experiment.hpp"
#include "bioaware/grasp/softhand_tree.hpp"
#include "bioaware/kinematics/hand_file.hpp"
#include "bioaware/physics/softhand_trial.hpp"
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
  if (!(o.closure_percent >= 0 && o.closure_percent <= 100))
    throw InputError("--closure", "must be in 0..100 %, got " + showValue(o.closure_percent));
  if (!(o.duration_s > 0 && o.duration_s <= 600))
    throw InputError("--duration", "must be in (0, 600] s, got " + showValue(o.duration_s));
  Json objects = Json::object();
  int failed = 0;
  std::string first_error;
  for (const std::string name : {"cylinder", "disk"}) {
    if (o.object != "all" && o.object != name) continue;
    const grasp::CylinderObject obj = name == "cylinder" ? grasp::thesisCylinder(m) : grasp::thesisDisk(m);
    Json t;
    try {
      t = grasp::softHandTrialJson(m, grasp::runSoftHandTrial(m, obj, o.closure_percent, o.duration_s));
    } catch (const InputError& e) {
      // A sweep over the objects keeps every object's result: this one's error is its result.
      if (o.object != "all") throw;
      t = {{"error", e.what()}};
      if (failed++ == 0) first_error = e.what();
    }
    t["object"] = {{"name", obj.name}, {"radius_m", obj.radius_m}, {"height_m", obj.height_m},
                   {"center_m", toJson(obj.center)}, {"axis", toJson(obj.axis)}};
    objects[name] = t;
  }
  if (failed == static_cast<int>(objects.size())) throw InputError("--object", "no object could be grasped: " + first_error);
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
struct SimulateOptions {
  std::string hand = "pisa_iit_softhand";
  std::string object;
  std::string physics = "physics/softhand_mujoco.yaml";
  double closure_percent = 100;
  bool no_torque = false;
  std::optional<double> duration_s, disk_height_mm;
};

Json simulate(const SimulateOptions& o) {
  const std::string path = modelFile(o.hand, "--hand");
  if (kinematics::handFormat(path) != kinematics::HandFormat::Yaml) {
    throw InputError("--hand", "the trial needs the SoftHand's YAML model (motor, PID, bands, pulleys), got '" + path + "'");
  }
  const grasp::SoftHandModel m = grasp::loadSoftHand(path);
  if (o.object != "cylinder" && o.object != "disk") throw InputError("--object", "expected cylinder or disk, got '" + o.object + "'");
  const physics::SoftHandPhysics p = physics::loadSoftHandPhysics(modelFile(o.physics, "--physics"));
  const kinematics::KinematicTree tree = grasp::softHandTree(m, kinematics::handGeometryFor(path));
  physics::SoftHandPhysics run = p;
  if (o.duration_s) {
    if (!(*o.duration_s > 0) || *o.duration_s > 600) throw InputError("--duration", "must be in (0, 600] s, got " + showValue(*o.duration_s));
    run.closure_duration_s = *o.duration_s;
  }
  double height = p.disk_lower_face_above_palm_m;
  if (o.disk_height_mm) {
    if (o.object != "disk") throw InputError("--disk-height-mm", "only for --object disk");
    if (!(*o.disk_height_mm >= 0) || *o.disk_height_mm > 100) throw InputError("--disk-height-mm", "must be within 0-100 mm, got " + showValue(*o.disk_height_mm));
    height = *o.disk_height_mm * 1e-3;
  }
  const grasp::CylinderObject obj = o.object == "cylinder" ? grasp::thesisCylinder(m) : physics::diskAt(m, height);
  const physics::SoftHandSimulation s = asOption("--closure", "closure_percent", [&] {
    return physics::simulateSoftHandTrial(m, tree, run, obj, o.closure_percent, !o.no_torque);
  });
  Json out = {{"hand", m.hand.name},
              {"object", {{"name", obj.name}, {"radius_m", obj.radius_m}, {"height_m", obj.height_m},
                          {"center_m", toJson(obj.center)}, {"axis", toJson(obj.axis)}}}};
  const Json sim = physics::softHandSimulationJson(s, tree);
  for (const auto& [key, value] : sim.items()) {
    if (key != "object") out[key] = value;
  }
  out["friction_coefficient"] = p.friction_coefficient;
  out["thesis"] = {{"grip_force_N", {25, 28}}, {"holding_torque_Nm", {3, 3.5}}};
  return out;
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
  auto sim = std::make_shared<SimulateOptions>();
  auto* simulate_cmd = grasp->add_subcommand("simulate", "PISA/IIT SoftHand (ch. 2.3) in MuJoCo: the closure motor on the tendon, the cylinder's palm force or the disk's holding torque");
  simulate_cmd->add_flag("--json", *json, "Print one JSON object on stdout");
  simulate_cmd->add_option("--hand", sim->hand, "SoftHand model YAML")->capture_default_str();
  simulate_cmd->add_option("--object", sim->object, "cylinder or disk")->required();
  simulate_cmd->add_option("--closure", sim->closure_percent, "commanded closure, 0-100 %")->capture_default_str();
  simulate_cmd->add_option("--physics", sim->physics, "MuJoCo scene parameters YAML")->capture_default_str();
  simulate_cmd->add_flag("--no-torque", sim->no_torque, "Skip the holding-torque ramp");
  simulate_cmd->add_option("--duration", sim->duration_s, "simulated time of the closure loop, s (default: the physics file's)");
  simulate_cmd->add_option("--disk-height-mm", sim->disk_height_mm, "the disk's lower face above the palm, mm (default: the physics file's)");
  simulate_cmd->callback([json, sim] { emit(simulate(*sim), *json); });
}

}  // namespace bioaware::cli
