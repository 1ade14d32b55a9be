// `bioaware kinematics describe|fk|ik|tendon`: THE First Hand's model, forward and inverse
// kinematics and tendon maps on the command line (contract in docs/kinematics.md).
#include <iostream>

#include "args.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/kinematics/forward_kinematics.hpp"
#include "bioaware/kinematics/inverse_kinematics.hpp"
#include "bioaware/kinematics/tendons.hpp"
#include "commands.hpp"

namespace bioaware::cli {
namespace {

using namespace kinematics;

Json describe(const HandModel& model) {
  Json fingers = Json::array();
  for (const Finger& f : model.fingers) {
    Json dh = Json::array();
    for (const DhRow& r : f.dh) {
      dh.push_back({{"a_m", r.a_m}, {"alpha_rad", r.alpha_rad}, {"d_m", r.d_m}, {"theta_offset_rad", r.theta_offset_rad}});
    }
    fingers.push_back({{"name", f.name},
                       {"base", matrixToJson(f.X_PB.matrix())},
                       {"dh", dh},
                       {"joint_limits_rad", matrixToJson(f.joint_limits_rad)},
                       {"dof_limits_rad", matrixToJson(f.dof_limits_rad)},
                       {"synergy", matrixToJson(f.S)}});
  }
  return {{"fingers", fingers}};
}

Json forward(const HandModel& model, const Eigen::VectorXd& q) {
  HandData data(model);
  handForwardKinematics(model, data, q);
  Json tips = Json::object(), jacobians = Json::object();
  for (std::size_t k = 0; k < model.fingers.size(); ++k) {
    const Finger& f = model.fingers[k];
    const Frame& tip = data.fingers[k].tip(f.joints());
    tips[f.name] = {{"position_m", toJson(tip.p)}, {"rotation", matrixToJson(tip.R)}};
    jacobians[f.name] = matrixToJson(data.fingers[k].J_sigma);
  }
  return {{"fingertips", tips}, {"jacobians", jacobians}};
}

struct KinematicsArgs {
  std::string model = "the_first_hand";
  bool json = false;
  std::string q, joints, servo, finger, target, start, method = "dls";
  double tolerance_m = 1e-6;
  int max_iterations = 200;
  bool history = false, strict = false;
};

/// fk's "outside_limits": each coordinate beyond its limits (the tendon maps refuse them).
Json violationsJson(const std::vector<LimitViolation>& v, bool dofs) {
  Json out = Json::array();
  for (const auto& x : v) {
    out.push_back({{dofs ? "q_index" : "joint_index", x.index}, {"finger", x.finger}, {dofs ? "dof" : "joint", x.local},
                   {"value_rad", x.value}, {"limits_rad", {x.lo, x.hi}}});
  }
  return out;
}

void addModelAndJson(CLI::App* cmd, KinematicsArgs& a) {
  cmd->add_option("--model", a.model, "Hand model: a YAML file or a model name")->capture_default_str();
  cmd->add_flag("--json", a.json, "Print one JSON object on stdout");
}

}  // namespace

void addKinematics(CLI::App& app) {
  auto a = std::make_shared<KinematicsArgs>();
  auto* kin = app.add_subcommand("kinematics", "THE First Hand: model, FK, IK, tendons (thesis ch. 1)");
  kin->require_subcommand(1);

  auto* describe_cmd = kin->add_subcommand("describe", "The model's fingers: base, DH rows, limits, synergy");
  addModelAndJson(describe_cmd, *a);
  describe_cmd->callback([a] { emit(describe(loadHandModel(modelFile(a->model, "--model"))), a->json); });

  auto* fk = kin->add_subcommand("fk", "Fingertip poses (palm frame) and Jacobians J·S (6 × dof)");
  addModelAndJson(fk, *a);
  auto* fk_q = fk->add_option("--q", a->q, "Actuated DoF, comma-separated, fingers in describe order (rad)");
  auto* fk_joints = fk->add_option("--joints", a->joints, "All joint angles instead of --q (rad)");
  fk_q->excludes(fk_joints);
  fk->add_flag("--strict", a->strict, "Refuse a pose outside the joint or DoF limits (exit 2) instead of listing it in outside_limits");
  fk->callback([a] {
    const HandModel model = loadHandModel(modelFile(a->model, "--model"));
    if (a->q.empty() && a->joints.empty()) throw InputError("--q", "give --q (actuated DoF) or --joints");
    const bool dofs = a->joints.empty();
    const Eigen::VectorXd given = dofs ? parseNumberList(a->q, "--q", model.nu) : parseNumberList(a->joints, "--joints", model.nq);
    const auto outside = dofs ? dofsOutsideLimits(model, given) : jointsOutsideLimits(model, given);
    if (!outside.empty()) {
      const LimitViolation& x = outside.front();
      const std::string option = dofs ? "--q" : "--joints";
      const std::string what = option + "[" + std::to_string(x.index) + "] (" + x.finger + (dofs ? " dof " : " joint ") +
                               std::to_string(x.local) + ")";
      const std::string problem = showValue(x.value) + " rad is outside the limits [" + showValue(x.lo) + ", " + showValue(x.hi) +
                                  "]" + (outside.size() > 1 ? " (and " + std::to_string(outside.size() - 1) + " more)" : "");
      if (a->strict) throw InputError(what, problem);
      std::cerr << "warning: " << what << ": " << problem << "; the pose is computed, listed in outside_limits\n";
    }
    Json out = forward(model, dofs ? model.jointsFromDofs(given) : given);
    out["outside_limits"] = violationsJson(outside, dofs);
    emit(out, a->json);
  });

  auto* ik = kin->add_subcommand("ik", "Fingertip position → the finger's actuated DoF (CLIK)");
  addModelAndJson(ik, *a);
  ik->add_option("--finger", a->finger, "Finger name")->required();
  ik->add_option("--target", a->target, "x,y,z in the palm frame (m)")->required();
  ik->add_option("--method", a->method, "pinv | dls | fictitious | synergy")->capture_default_str();
  ik->add_option("--start", a->start, "Start DoF, comma-separated (default: rest pose, clamped to limits)");
  ik->add_option("--tolerance-m", a->tolerance_m, "Position tolerance (m)")->capture_default_str();
  ik->add_option("--max-iterations", a->max_iterations, "Iterations per start")->capture_default_str();
  ik->add_flag("--history", a->history, "Include the error of every iteration");
  ik->callback([a] {
    const HandModel model = loadHandModel(modelFile(a->model, "--model"));
    const Finger& f = model.fingers[static_cast<std::size_t>(model.fingerIndex(a->finger))];
    IkOptions o;
    o.method = parseIkMethod(a->method);
    if (!(a->tolerance_m > 0)) throw InputError("--tolerance-m", "must be positive, got " + showValue(a->tolerance_m));
    if (a->max_iterations < 1) throw InputError("--max-iterations", "must be at least 1, got " + std::to_string(a->max_iterations));
    o.tolerance_m = a->tolerance_m;
    o.max_iterations = a->max_iterations;
    o.record_history = a->history;
    const Eigen::Vector3d target = parseNumberList(a->target, "--target", 3);
    const Eigen::VectorXd start = a->start.empty() ? f.restDofs() : parseNumberList(a->start, "--start", f.dofs());
    FingerData data(f);
    const IkResult r = solveFingerIk(f, data, target, start, o);
    Json out{{"status", toString(r.status)},
             {"q", toJson(r.sigma)},
             {"residual_m", r.residual_m},
             {"iterations", r.iterations},
             {"finger", f.name},
             {"method", toString(o.method)},
             {"q_joints", toJson(r.q)},
             {"position_m", toJson(r.position_m)},
             {"starts", r.starts}};
    if (a->history) out["error_history_m"] = r.error_history_m;
    emit(out, a->json);
  });

  auto* tendon = kin->add_subcommand("tendon", "Actuated DoF → servo angles (1.4)–(1.7), or --servo the inverse");
  addModelAndJson(tendon, *a);
  auto* t_q = tendon->add_option("--q", a->q, "Actuated DoF, comma-separated (rad)");
  auto* t_servo = tendon->add_option("--servo", a->servo, "Servo angles, comma-separated (rad)");
  t_q->excludes(t_servo);
  tendon->callback([a] {
    const HandModel model = loadHandModel(modelFile(a->model, "--model"));
    if (!a->q.empty()) {
      const Eigen::VectorXd sigma = parseNumberList(a->q, "--q", model.nu);
      const Eigen::VectorXd servo = servoAnglesFromDofs(model, sigma);
      const Eigen::VectorXd rest = servoAnglesFromDofs(model, model.restDofs());
      emit({{"servo_rad", toJson(servo)}, {"move_time_from_rest_s", servoMoveTime(model, rest, servo)}}, a->json);
    } else if (!a->servo.empty()) {
      const Eigen::VectorXd sigma = dofsFromServoAngles(model, parseNumberList(a->servo, "--servo", model.nu));
      emit({{"q", toJson(sigma)}, {"q_joints", toJson(model.jointsFromDofs(sigma))}}, a->json);
    } else {
      throw InputError("--q", "give --q (actuated DoF) or --servo (servo angles)");
    }
  });
}

}  // namespace bioaware::cli
