// `grasp analyze` and `grasp optimal` requests: parsing, solving, result objects.
#include "bioaware/grasp/request.hpp"

#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "bioaware/core/error.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/grasp/analysis.hpp"
#include "bioaware/grasp/ferrari_canny.hpp"
#include "bioaware/grasp/hand_grasp.hpp"
#include "bioaware/grasp/optimal_grasp.hpp"
#include "bioaware/grasp/synergies.hpp"
#include "bioaware/kinematics/hand_file.hpp"
#include "bioaware/kinematics/hand_model.hpp"

namespace bioaware::grasp {

namespace kin = bioaware::kinematics;

namespace {

const Json* optionalMember(const Json& j, const std::string& key) { return json::optional(j, key); }

// Every key a request may hold: a misspelt one ("preload" for preload_N) would otherwise be
// ignored and the grasp computed without it.
const std::vector<std::string> kAnalyzeKeys = {
    "hand", "q_joints_rad", "contacts", "object_center_m", "contact_stiffness_N_per_m", "joint_stiffness_Nm_per_rad",
    "preload_N", "synergy", "control", "input", "friction_coefficient"};
const std::vector<std::string> kOptimalKeys = {
    "hand", "q_joints_rad", "contacts", "object_center_m", "contact_stiffness_N_per_m", "joint_stiffness_Nm_per_rad",
    "friction_coefficient", "min_normal_force_N", "external_wrench", "object_weight_N", "gravity_direction"};

/// What the analyses need of a grasp, from a YAML (DH) hand or a kinematic tree (URDF, MJCF).
struct RequestGrasp {
  int nq = 0;                 ///< the hand's joints (YAML: DH joints; trees: independent joints)
  std::string hand_name;
  Eigen::VectorXd q;
  std::vector<Contact> contacts;
  Eigen::Vector3d object_center = Eigen::Vector3d::Zero();
  Eigen::MatrixXd G, J;
  std::vector<int> contact_joints;  ///< joints that move some contact (the optimal grasp's variables)
  std::function<Eigen::MatrixXd(const Eigen::VectorXd&)> omega;  ///< Ω under a preload (2.4)
};

/// A stiffness given as a positive number or an n × n matrix.
Eigen::MatrixXd stiffness(const Json& j, int n, const std::string& field) {
  if (j.is_number()) return stiffnessMatrix(Eigen::MatrixXd::Constant(1, 1, json::number(j, field)), n, field);
  return stiffnessMatrix(json::matrix(j, field, n, n), n, field);
}

ContactType contactType(const Json& c, const std::string& at) {
  return c.contains("type") ? parseContactType(json::string(c["type"], at + ".type"), at + ".type") : ContactType::HardFinger;
}

const Json& contactList(const Json& request) {
  const Json& list = json::member(request, "contacts", "");
  if (!list.is_array() || list.empty()) throw InputError("contacts", "expected a non-empty array of contacts");
  return list;
}

/// Contacts on a DH hand's fingers: {"finger", "link": 1..n, "point_m" (palm frame), "normal", "type"}.
std::vector<ContactSpec> contactSpecs(const Json& request) {
  const Json& list = contactList(request);
  std::vector<ContactSpec> specs;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "contacts[" + std::to_string(i) + "]";
    const Json& c = list[i];
    json::onlyKeys(c, at, {"finger", "type", "link", "point_m", "normal"});
    ContactSpec s;
    s.finger = json::string(json::member(c, "finger", at), at + ".finger");
    s.type = contactType(c, at);
    if (const Json* l = optionalMember(c, "link")) {
      const double v = json::number(*l, at + ".link");
      if (v != std::floor(v)) throw InputError(at + ".link", "must be an integer, got " + showValue(v));
      s.link = static_cast<int>(v);
    }
    if (const Json* p = optionalMember(c, "point_m")) s.point_m = Eigen::Vector3d(json::vector(*p, at + ".point_m", 3));
    if (const Json* n = optionalMember(c, "normal")) s.normal = Eigen::Vector3d(json::vector(*n, at + ".normal", 3));
    specs.push_back(s);
  }
  return specs;
}

/// Contacts on a tree's links: {"link": NAME, "point_m" (in the link's frame), "normal" (root frame), "type"}.
std::vector<LinkContactSpec> linkContactSpecs(const Json& request) {
  const Json& list = contactList(request);
  std::vector<LinkContactSpec> specs;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "contacts[" + std::to_string(i) + "]";
    const Json& c = list[i];
    if (c.is_object() && c.contains("finger")) {
      throw InputError(at + ".finger", "a URDF/MJCF hand takes contacts by link name: {\"link\": NAME, \"point_m\": [x,y,z] in that link's frame}");
    }
    json::onlyKeys(c, at, {"type", "link", "point_m", "normal"});
    LinkContactSpec s;
    s.link = json::string(json::member(c, "link", at), at + ".link");
    s.type = contactType(c, at);
    if (const Json* p = optionalMember(c, "point_m")) s.point_m = Eigen::Vector3d(json::vector(*p, at + ".point_m", 3));
    if (const Json* n = optionalMember(c, "normal")) s.normal = Eigen::Vector3d(json::vector(*n, at + ".normal", 3));
    specs.push_back(s);
  }
  return specs;
}

RequestGrasp graspFromRequest(const Json& request) {
  const std::string path = findModel(json::string(json::member(request, "hand", ""), "hand"), "hand").string();
  std::optional<Eigen::Vector3d> center;
  if (const Json* o = optionalMember(request, "object_center_m")) center = Eigen::Vector3d(json::vector(*o, "object_center_m", 3));
  RequestGrasp r;
  if (kin::handFormat(path) == kin::HandFormat::Yaml) {
    auto model = std::make_shared<const kin::HandModel>(kin::loadHandModel(path));
    r.nq = model->nq;
    r.hand_name = model->name;
    r.q = json::vector(json::member(request, "q_joints_rad", ""), "q_joints_rad", model->nq);
    auto hg = std::make_shared<const HandGrasp>(buildHandGrasp(*model, r.q, contactSpecs(request), center));
    r.contacts = hg->contacts;
    r.object_center = hg->object_center;
    r.G = hg->G;
    r.J = hg->J;
    // The joints of the fingers in contact.
    std::vector<bool> used(model->fingers.size(), false);
    for (int f : hg->finger) used[static_cast<std::size_t>(f)] = true;
    for (std::size_t f = 0; f < model->fingers.size(); ++f) {
      if (!used[f]) continue;
      for (int j = 0; j < model->fingers[f].joints(); ++j) r.contact_joints.push_back(model->fingers[f].joint_offset + j);
    }
    const Eigen::VectorXd q = r.q;
    r.omega = [model, hg, q](const Eigen::VectorXd& preload) { return preloadOmega(*model, *hg, q, preload); };
    return r;
  }
  auto tree = std::make_shared<const kin::KinematicTree>(kin::loadHandFile(path).tree);
  r.nq = tree->nq;
  r.hand_name = tree->name;
  r.q = json::vector(json::member(request, "q_joints_rad", ""), "q_joints_rad", tree->nq);
  auto tg = std::make_shared<const TreeGrasp>(buildTreeGrasp(*tree, r.q, linkContactSpecs(request), center));
  r.contacts = tg->contacts;
  r.object_center = tg->object_center;
  r.G = tg->G;
  r.J = tg->J;
  r.contact_joints = tg->moving_coordinates;
  const Eigen::VectorXd q = r.q;
  r.omega = [tree, tg, q](const Eigen::VectorXd& preload) { return treePreloadOmega(*tree, *tg, q, preload); };
  return r;
}

Json contactsJson(const std::vector<Contact>& contacts) {
  Json out = Json::array();
  for (const auto& c : contacts) {
    out.push_back({{"type", toString(c.type)}, {"point_m", toJson(c.p_PC)}, {"normal", toJson(c.normal)}});
  }
  return out;
}

}  // namespace

Json analyzeGrasp(const Json& request) {
  if (!request.is_object()) throw InputError("request", "expected a JSON object");
  json::onlyKeys(request, "", kAnalyzeKeys);
  const RequestGrasp hg = graspFromRequest(request);
  const int c = static_cast<int>(hg.G.cols()), nq = hg.nq;

  GraspLinearization g;
  g.G = hg.G;
  g.J = hg.J;
  g.Kc = stiffness(json::member(request, "contact_stiffness_N_per_m", ""), c, "contact_stiffness_N_per_m");
  const Eigen::MatrixXd Kq = stiffness(json::member(request, "joint_stiffness_Nm_per_rad", ""), nq, "joint_stiffness_Nm_per_rad");
  Eigen::VectorXd preload = Eigen::VectorXd::Zero(c);
  if (const Json* p = optionalMember(request, "preload_N")) preload = json::vector(*p, "preload_N", c);
  g.Omega = hg.omega(preload);
  validate(g);
  const QuasiStaticSolution qs = solveQuasiStatic(g);

  const Json& syn = json::member(request, "synergy", "");
  json::onlyKeys(syn, "synergy", {"kind", "S", "R", "Ka_Nm_per_rad"});
  const std::string kind = json::string(json::member(syn, "kind", "synergy"), "synergy.kind");
  std::string control = "position";
  if (const Json* ctl = optionalMember(request, "control")) control = json::string(*ctl, "control");
  if (control != "position" && control != "force") {
    throw InputError("control", "expected 'position' or 'force', got " + showValue(control));
  }
  SynergyMap map;
  Eigen::MatrixXd joint_subspace;  // δq allowed with the synergy inputs held (for the stiffness)
  Eigen::MatrixXd Kjoint = Kq;
  int inputs = 0;
  if (kind == "soft") {
    const Eigen::MatrixXd S = json::matrix(json::member(syn, "S", "synergy"), "synergy.S", nq);
    inputs = static_cast<int>(S.cols());
    map = control == "position" ? softPositionMap(qs.Q_tau, Kq, S) : softForceMap(qs.Q_tau, Kq, S);
    joint_subspace = Eigen::MatrixXd::Identity(nq, nq);
  } else if (kind == "adaptive") {
    const Eigen::MatrixXd R = json::matrix(json::member(syn, "R", "synergy"), "synergy.R", -1, nq);
    inputs = static_cast<int>(R.rows());
    if (const Json* ka = optionalMember(syn, "Ka_Nm_per_rad")) Kjoint = stiffness(*ka, nq, "synergy.Ka_Nm_per_rad");
    map = control == "position" ? adaptivePositionMap(qs.Q_tau, Kjoint, R) : adaptiveForceMap(qs.Q_tau, Kjoint, R);
    joint_subspace = nullBasis(R);
  } else {
    throw InputError("synergy.kind", "expected 'soft' or 'adaptive', got " + showValue(kind));
  }
  if (!map.ok()) throw InputError("synergy", map.reason);
  const Eigen::VectorXd input = json::vector(json::member(request, "input", ""), "input", inputs);
  const Eigen::VectorXd dq = map.dq_per_input * input;
  const GraspResponse r = graspResponse(qs, dq, Eigen::VectorXd::Zero(6));

  FerrariCannyOptions fc;
  if (const Json* mu = optionalMember(request, "friction_coefficient")) fc.friction_coefficient = json::number(*mu, "friction_coefficient");
  const FerrariCannyResult eps = ferrariCannyEpsilon(hg.contacts, hg.object_center, fc);
  const GraspMatrixQuality gq = graspMatrixQuality(g.G);
  const Ellipsoid ell = manipulabilityEllipsoid(qs, map.dq_per_input);

  Json quality = {{"min_singular_value_G", gq.min_singular_value},
                  {"isotropy_G", gq.isotropy},
                  {"ferrari_canny_epsilon", eps.epsilon},
                  {"force_closure", eps.force_closure},
                  {"friction_coefficient", fc.friction_coefficient},
                  {"torque_scale_m", eps.torque_scale_m}};
  if (!eps.reason.empty()) quality["epsilon_reason"] = eps.reason;

  Json out;
  out["G"] = matrixToJson(g.G);
  out["J"] = matrixToJson(g.J);
  out["Kc"] = matrixToJson(g.Kc);
  out["Kq"] = matrixToJson(kind == "adaptive" ? Kjoint : Kq);
  out["dq_rad"] = toJson(r.dq);
  out["df_N"] = toJson(r.df);
  out["du"] = toJson(r.du);
  out["dtau_Nm"] = toJson(r.dtau);
  out["internal_forces_basis"] = matrixToJson(controllableInternalForces(qs, map.dq_per_input));
  out["quality"] = quality;
  out["object_center_m"] = toJson(hg.object_center);
  out["contacts"] = contactsJson(hg.contacts);
  out["object_status"] = toString(qs.status);
  out["control"] = control;
  out["synergy_force_per_input"] = matrixToJson(map.force_per_position);
  out["all_internal_forces_basis"] = matrixToJson(internalForcesBasis(g.G));
  out["rigid_body_motions"] = matrixToJson(rigidBodyMotions(g.G, g.J, Eigen::MatrixXd::Identity(nq, nq)));
  out["grasp_stiffness"] = matrixToJson(graspStiffness(g, Kjoint, joint_subspace));
  out["manipulability"] = {{"semi_axes", toJson(ell.semi_axes)}, {"axes", matrixToJson(ell.axes)}};
  out["Omega"] = matrixToJson(g.Omega);
  return out;
}

Json optimalGrasp(const Json& request) {
  if (!request.is_object()) throw InputError("request", "expected a JSON object");
  json::onlyKeys(request, "", kOptimalKeys);
  const RequestGrasp hg = graspFromRequest(request);
  const int c = static_cast<int>(hg.G.cols());
  const Eigen::VectorXd& q = hg.q;

  // Only the joints that move a contact are variables (for a DH hand: the fingers in contact).
  const std::vector<int>& joints = hg.contact_joints;
  const int n = static_cast<int>(joints.size());
  OptimalGraspProblem p;
  p.contacts = hg.contacts;
  p.G = hg.G;
  p.J.resize(c, n);
  p.q_t.resize(n);
  for (int k = 0; k < n; ++k) {
    p.J.col(k) = hg.J.col(joints[static_cast<std::size_t>(k)]);
    p.q_t(k) = q(joints[static_cast<std::size_t>(k)]);
  }
  const Json* kc = optionalMember(request, "contact_stiffness_N_per_m");
  p.Kf = kc ? stiffness(*kc, c, "contact_stiffness_N_per_m") : 3000.0 * Eigen::MatrixXd::Identity(c, c);
  const Json* kq = optionalMember(request, "joint_stiffness_Nm_per_rad");
  const Eigen::MatrixXd Kall = kq ? stiffness(*kq, hg.nq, "joint_stiffness_Nm_per_rad")
                                  : 300.0 * Eigen::MatrixXd::Identity(hg.nq, hg.nq);
  p.Ktau.resize(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) p.Ktau(a, b) = Kall(joints[static_cast<std::size_t>(a)], joints[static_cast<std::size_t>(b)]);
  if (const Json* mu = optionalMember(request, "friction_coefficient")) {
    p.mu = json::number(*mu, "friction_coefficient");
    if (p.mu < 0) throw InputError("friction_coefficient", "must be >= 0, got " + showValue(p.mu));
  }
  if (const Json* fm = optionalMember(request, "min_normal_force_N")) {
    p.min_normal_force_N = json::number(*fm, "min_normal_force_N");
    if (p.min_normal_force_N < 0) throw InputError("min_normal_force_N", "must be >= 0, got " + showValue(p.min_normal_force_N));
  }
  if (const Json* w = optionalMember(request, "external_wrench")) {
    p.external_wrench = json::vector(*w, "external_wrench", 6);
  }
  if (const Json* wt = optionalMember(request, "object_weight_N")) {
    const double W = json::number(*wt, "object_weight_N");
    if (W < 0) throw InputError("object_weight_N", "must be >= 0, got " + showValue(W));
    Eigen::Vector3d d(0, 0, -1);
    if (const Json* gd = optionalMember(request, "gravity_direction")) {
      d = json::vector(*gd, "gravity_direction", 3);
      if (!(d.norm() > 0)) throw InputError("gravity_direction", "must be non-zero");
      d.normalize();
    }
    p.external_wrench.head<3>() += W * d;
  }
  const OptimalGraspResult r = solveOptimalGrasp(p);

  Eigen::VectorXd q_full = q, qr_full = q, tau_full = Eigen::VectorXd::Zero(hg.nq);
  for (int k = 0; k < n; ++k) {
    const int j = joints[static_cast<std::size_t>(k)];
    q_full(j) = r.q(k);
    qr_full(j) = r.q_r(k);
    tau_full(j) = r.tau(k);
  }
  Json residuals = Json::array();
  for (const auto& res : r.residuals) {
    residuals.push_back({{"name", res.name}, {"value", res.value}, {"kind", res.equality ? "equality" : "inequality"}});
  }
  Json out;
  out["status"] = r.feasible ? "optimal" : "infeasible";
  out["feasible"] = r.feasible;
  out["solver_status"] = r.solver_status;
  if (!r.reason.empty()) out["reason"] = r.reason;
  if (r.feasible && p.external_wrench.isZero() && p.min_normal_force_N == 0) {
    out["note"] = "no external wrench and no minimum normal force: the optimum is the trivial q = q_r = q_t, f = 0";
  }
  out["q_rad"] = toJson(q_full);
  out["q_r_rad"] = toJson(qr_full);
  out["f_N"] = toJson(r.f);
  out["tau_Nm"] = toJson(tau_full);
  out["cost_Nm"] = r.cost;
  out["max_violation"] = r.max_violation;
  out["evaluations"] = r.evaluations;
  out["residuals"] = residuals;
  out["external_wrench"] = toJson(p.external_wrench);
  out["contacts"] = contactsJson(hg.contacts);
  out["G"] = matrixToJson(p.G);
  out["J"] = matrixToJson(hg.J);
  return out;
}

}  // namespace bioaware::grasp
