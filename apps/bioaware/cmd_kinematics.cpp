// `bioaware kinematics describe|fk|ik|tendon|export`: hand models (YAML DH hands, URDF, MJCF),
// forward and inverse kinematics, tendon maps and export (contract in docs/kinematics.md).
#include <filesystem>
#include <fstream>
#include <iostream>

#include "args.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/grasp/softhand_tree.hpp"
#include "bioaware/kinematics/forward_kinematics.hpp"
#include "bioaware/kinematics/inverse_kinematics.hpp"
#include "bioaware/kinematics/mjcf.hpp"
#include "bioaware/kinematics/tendons.hpp"
#include "bioaware/kinematics/tree_ik.hpp"
#include "bioaware/kinematics/tree_json.hpp"
#include "bioaware/kinematics/urdf.hpp"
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

/// The DH joints' names in the order of `--joints` for a YAML hand: `<finger>_j<i>`.
std::vector<std::string> dhJointNames(const HandModel& model) {
  std::vector<std::string> names;
  for (const Finger& f : model.fingers) {
    for (int i = 1; i <= f.joints(); ++i) names.push_back(f.name + "_j" + std::to_string(i));
  }
  return names;
}

Json treePoses(const KinematicTree& tree, const Eigen::VectorXd& q) {
  TreeData data(tree);
  treeForwardKinematicsChecked(tree, data, q, "--joints");
  return linkPosesJson(tree, data);
}

struct KinematicsArgs {
  std::string model = "the_first_hand";
  bool json = false;
  std::string q, joints, servo, finger, link, point, target, start, method = "dls";
  double tolerance_m = 1e-6;
  int max_iterations = 200;
  bool history = false, strict = false;
  std::string format, out;
};

HandFile loadModel(const KinematicsArgs& a) { return grasp::loadHandWithActuation(modelFile(a.model, "--model")); }

/// The file at `path` replaced by `text` only once it is fully written (a temporary beside it,
/// then a rename), so that a failed export leaves the previous file whole.
void writeReplacing(const std::string& path, const std::string& text, const std::string& field) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.empty() || fs::is_directory(target)) throw InputError(field, "is a directory or empty: '" + path + "'");
  const fs::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(field, "cannot write '" + path + "'");
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw InputError(field, "cannot write '" + path + "'");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(field, "cannot write '" + path + "'");
  }
}


/// fk's "outside_limits": each coordinate beyond its limits (the tendon maps refuse them).
Json violationsJson(const std::vector<LimitViolation>& v, bool dofs) {
  Json out = Json::array();
  for (const auto& x : v) {
    out.push_back({{dofs ? "q_index" : "joint_index", x.index}, {"finger", x.finger}, {dofs ? "dof" : "joint", x.local},
                   {"value_rad", x.value_rad}, {"limits_rad", {x.lo_rad, x.hi_rad}}});
  }
  return out;
}

Json treeIk(const HandFile& h, const KinematicsArgs& a) {
  const KinematicTree& tree = h.tree;
  std::string link_name = a.link;
  if (link_name.empty()) {
    if (a.finger.empty()) throw InputError("--link", "give --link NAME (or --finger F for the link F_tip)");
    link_name = a.finger + "_tip";
  }
  const int link = tree.linkIndex(link_name, a.link.empty() ? "--finger" : "--link");
  if (a.method != "dls") throw InputError("--method", "a kinematic tree is solved by damped least squares ('dls'), got '" + a.method + "'");
  IkOptions o;
  if (!(a.tolerance_m > 0)) throw InputError("--tolerance-m", "must be positive, got " + showValue(a.tolerance_m));
  if (a.max_iterations < 1) throw InputError("--max-iterations", "must be at least 1, got " + std::to_string(a.max_iterations));
  o.tolerance_m = a.tolerance_m;
  o.max_iterations = a.max_iterations;
  o.record_history = a.history;
  const Eigen::Vector3d target = parseNumberList(a.target, "--target", 3);
  const Eigen::Vector3d point = a.point.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(parseNumberList(a.point, "--point", 3));
  const Eigen::MatrixX2d L = tree.coordinateLimits();
  const Eigen::VectorXd start = a.start.empty() ? Eigen::VectorXd(Eigen::VectorXd::Zero(tree.nq).cwiseMax(L.col(0)).cwiseMin(L.col(1)))
                                                : parseNumberList(a.start, "--start", tree.nq);
  TreeData data(tree);
  const TreeIkResult r = solveTreeIk(tree, data, link, point, target, start, o);
  Json out{{"status", toString(r.status)},
           {"q", toJson(r.q)},
           {"residual_m", r.residual_m},
           {"iterations", r.iterations},
           {"link", link_name},
           {"method", "dls"},
           {"position_m", toJson(r.position_m)},
           {"starts", r.starts},
           {"joint_names", tree.jointNames()}};
  if (a.history) out["error_history_m"] = r.error_history_m;
  return out;
}

void addModelAndJson(CLI::App* cmd, KinematicsArgs& a) {
  cmd->add_option("--model", a.model, "Hand model: a YAML, URDF or MJCF file, or a model name")->capture_default_str();
  cmd->add_flag("--json", a.json, "Print one JSON object on stdout");
}

}  // namespace

void addKinematics(CLI::App& app) {
  auto a = std::make_shared<KinematicsArgs>();
  auto* kin = app.add_subcommand("kinematics", "THE First Hand: model, FK, IK, tendons (thesis ch. 1)");
  kin->require_subcommand(1);

  auto* describe_cmd = kin->add_subcommand("describe", "The model: fingers (YAML: base, DH rows, limits, synergy) or links and joints (URDF, MJCF)");
  addModelAndJson(describe_cmd, *a);
  describe_cmd->callback([a] {
    const HandFile h = loadModel(*a);
    Json out;
    if (h.dh) {
      out = describe(*h.dh);
      out["joint_names"] = dhJointNames(*h.dh);
    } else {
      out = treeDescriptionJson(h.tree);
    }
    out["format"] = toString(h.format);
    if (h.dh) out["tree"] = treeDescriptionJson(h.tree);
    emit(out, a->json);
  });

  auto* fk = kin->add_subcommand("fk", "Link poses (root frame); YAML hands also fingertips and Jacobians J·S (6 × dof)");
  addModelAndJson(fk, *a);
  auto* fk_q = fk->add_option("--q", a->q, "Actuated DoF (YAML) or synergy inputs (URDF/MJCF), comma-separated (rad, m)");
  auto* fk_joints = fk->add_option("--joints", a->joints, "Joint values instead of --q: YAML all DH joints, URDF/MJCF the joint_names of describe");
  fk_q->excludes(fk_joints);
  fk->add_flag("--strict", a->strict, "Refuse a pose outside the joint or DoF limits (exit 2) instead of listing it in outside_limits");
  fk->callback([a] {
    const HandFile h = loadModel(*a);
    if (a->q.empty() && a->joints.empty()) throw InputError("--q", "give --q (actuated DoF) or --joints");
    if (h.dh) {
      const HandModel& model = *h.dh;
      const bool dofs = a->joints.empty();
      const Eigen::VectorXd given = dofs ? parseNumberList(a->q, "--q", model.nu) : parseNumberList(a->joints, "--joints", model.nq);
      const auto outside = dofs ? dofsOutsideLimits(model, given) : jointsOutsideLimits(model, given);
      if (!outside.empty()) {
        const LimitViolation& x = outside.front();
        const std::string option = dofs ? "--q" : "--joints";
        const std::string what = option + "[" + std::to_string(x.index) + "] (" + x.finger + (dofs ? " dof " : " joint ") +
                                 std::to_string(x.local) + ")";
        const std::string problem = showValue(x.value_rad) + " rad is outside the limits [" + showValue(x.lo_rad) + ", " + showValue(x.hi_rad) +
                                    "]" + (outside.size() > 1 ? " (and " + std::to_string(outside.size() - 1) + " more)" : "");
        if (a->strict) throw InputError(what, problem);
        std::cerr << "warning: " << what << ": " << problem << "; the pose is computed, listed in outside_limits\n";
      }
      const Eigen::VectorXd q = dofs ? model.jointsFromDofs(given) : given;
      Json out = forward(model, q);
      out["outside_limits"] = violationsJson(outside, dofs);
      out["links"] = treePoses(h.tree, treeCoordinatesFromHandJoints(model, h.tree, q));
      emit(out, a->json);
      return;
    }
    const KinematicTree& tree = h.tree;
    const Eigen::VectorXd q = a->joints.empty() ? tree.jointsFromInputs(parseNumberList(a->q, "--q", tree.inputs()))
                                                : parseNumberList(a->joints, "--joints", tree.nq);
    TreeData data(tree);
    treeForwardKinematicsChecked(tree, data, q, "--joints");
    emit({{"links", linkPosesJson(tree, data)}, {"joint_names", tree.jointNames()}, {"q_joints", toJson(q)},
          {"joints", jointValuesJson(tree, data)}},
         a->json);
  });

  auto* ik = kin->add_subcommand("ik", "Fingertip (or any link's point) position → the finger's actuated DoF (CLIK)");
  addModelAndJson(ik, *a);
  ik->add_option("--finger", a->finger, "Finger name (URDF/MJCF: the link <finger>_tip)");
  ik->add_option("--link", a->link, "A link of the tree instead of a finger (solved on the tree)");
  ik->add_option("--point", a->point, "x,y,z of the point in the link's frame (m; default its origin)");
  ik->add_option("--target", a->target, "x,y,z in the palm frame (m)")->required();
  ik->add_option("--method", a->method, "pinv | dls | fictitious | synergy")->capture_default_str();
  ik->add_option("--start", a->start, "Start DoF, comma-separated (default: rest pose, clamped to limits)");
  ik->add_option("--tolerance-m", a->tolerance_m, "Position tolerance (m)")->capture_default_str();
  ik->add_option("--max-iterations", a->max_iterations, "Iterations per start")->capture_default_str();
  ik->add_flag("--history", a->history, "Include the error of every iteration");
  ik->callback([a] {
    const HandFile h = loadModel(*a);
    if (!h.dh || !a->link.empty() || !a->point.empty()) {
      emit(treeIk(h, *a), a->json);
      return;
    }
    if (a->finger.empty()) throw InputError("--finger", "give --finger NAME (or --link NAME)");
    const HandModel& model = *h.dh;
    const Finger& f = model.fingers[static_cast<std::size_t>(model.fingerIndex(a->finger))];
    IkOptions o;
    o.method = asOption("--method", "method", [&] { return parseIkMethod(a->method); });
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
    const HandFile h = loadModel(*a);
    if (!h.dh) throw InputError("--model", std::string("tendon maps need a YAML hand with tendons and a servo, got a ") + toString(h.format) + " model");
    const HandModel& model = *h.dh;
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

  auto* exp = kin->add_subcommand("export", "The model as URDF or MJCF (any model, the YAML hands included)");
  addModelAndJson(exp, *a);
  exp->add_option("--format", a->format, "urdf | mjcf")->required();
  exp->add_option("--out", a->out, "File to write")->required();
  exp->callback([a] {
    if (a->format != "urdf" && a->format != "mjcf") throw InputError("--format", "expected 'urdf' or 'mjcf', got '" + a->format + "'");
    const HandFile h = loadModel(*a);
    const KinematicTree& tree = h.tree;
    const std::string text = a->format == "urdf" ? writeUrdf(tree) : writeMjcf(tree);
    writeReplacing(a->out, text, "--out");
    int moving = 0, mimic = 0;
    for (const TreeLink& l : tree.links) {
      moving += l.joint.isMoving() && l.parent >= 0;
      mimic += l.joint.isMimic();
    }
    Json tendons = Json::array();
    for (const FixedTendon& t : tree.tendons) tendons.push_back(t.name);
    emit({{"format", a->format},
          {"out", a->out},
          {"model", tree.name},
          {"links", tree.links.size()},
          {"moving_joints", moving},
          {"mimic_joints", mimic},
          {"joint_names", tree.jointNames()},
          {"tendons", tendons},
          {"bytes", text.size()}},
         a->json);
  });
}

}  // namespace bioaware::cli
