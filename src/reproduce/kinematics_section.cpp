// `reproduce kinematics`: the IK experiment of ch. 1.5.2 — the thesis's q_t of thumb and
// index (1.36) → fingertip targets → CLIK from the rest pose with every method (figs. 1.9,
// 1.10) — plus random round trips and the servo time of the move.
#include <random>

#include "bioaware/kinematics/forward_kinematics.hpp"
#include "bioaware/kinematics/inverse_kinematics.hpp"
#include "bioaware/kinematics/tendons.hpp"
#include "bioaware/reproduce/sections.hpp"
#include "bioaware/core/model_path.hpp"

namespace bioaware::reproduce {
namespace {

using namespace kinematics;

constexpr IkMethod kMethods[] = {IkMethod::Pinv, IkMethod::Dls, IkMethod::Fictitious, IkMethod::Synergy};

/// The finger's frame origins (palm frame) at σ, for drawing.
std::vector<Eigen::Vector3d> fingerPolyline(const Finger& f, const Eigen::VectorXd& sigma) {
  FingerData d(f);
  fingerForwardKinematics(f, d, f.S * sigma);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= f.joints(); ++i) points.push_back(d.frames[static_cast<std::size_t>(i)].p);
  return points;
}

Json ikExperiment(Context& ctx, const HandModel& hand, const std::string& finger_name,
                  const Eigen::VectorXd& q_t, const std::string& figure_id) {
  const Finger& f = hand.fingers[static_cast<std::size_t>(hand.fingerIndex(finger_name))];
  FingerData data(f);
  const Eigen::Vector3d target = fingertipPosition(f, f.S * q_t);
  Json out{{"q_t_rad", toJson(q_t)}, {"target_m", toJson(target)}};
  Plot plot;
  plot.file = "fig" + figure_id.substr(3, 1) + "_" + figure_id.substr(5) + "_" + finger_name + "_ik_error.png";
  plot.title = "IK position error, " + finger_name + " (thesis " + figure_id + ")";
  plot.xlabel = "iteration";
  plot.ylabel = "position error ‖p_d − p‖ (m)";
  plot.logy = true;
  plot.caption = "From the rest pose to the fingertip of the thesis's q_t (1.36); every method of ch. 1.4.";
  for (IkMethod m : kMethods) {
    IkOptions o;
    o.method = m;
    o.record_history = true;
    o.tolerance_m = 1e-9;  // run well past the 1e-6 m contract to show the convergence rate
    o.closed_form = false;  // figs. 1.9–1.10 are the CLIK's convergence, not the closed form's start
    const IkResult r = solveFingerIk(f, data, target, f.restDofs(), o);
    int to_micron = 0;
    while (to_micron < static_cast<int>(r.error_history_m.size()) && r.error_history_m[static_cast<std::size_t>(to_micron)] > 1e-6) ++to_micron;
    out[toString(m)] = {{"status", toString(r.status)},
                        {"q", toJson(r.sigma)},
                        {"residual_m", r.residual_m},
                        {"iterations", r.iterations},
                        {"iterations_to_1um", to_micron},
                        {"error_history_m", r.error_history_m}};
    Plot::Series s;
    s.label = toString(m);
    for (std::size_t i = 0; i < r.error_history_m.size(); ++i) {
      s.x.push_back(static_cast<double>(i));
      s.y.push_back(std::max(r.error_history_m[i], 1e-12));
    }
    s.style = "-o";
    plot.series.push_back(s);
    if (m == IkMethod::Synergy) {
      // The thesis plots this run (synergy J·S, (1.23)) without numbers: ours is recorded
      // beside a null thesis value.
      ctx.addFigure({figure_id, finger_name + " IK with synergies (1.23): iterations to 1 µm", std::nullopt,
                     static_cast<double>(to_micron), "iterations", "lower", "prediction", "nominal"});
      ctx.addFigure({figure_id + "-residual", finger_name + " IK with synergies (1.23): final position error",
                     std::nullopt, r.residual_m, "m", "lower", "prediction", "nominal"});
    }
  }
  plot.figures = {figure_id, figure_id + "-residual"};
  ctx.addPlot(plot);
  return out;
}

Json roundTrips(Context& ctx, const HandModel& hand) {
  const int trials = ctx.quick() ? 100 : 1000;
  std::mt19937 rng(1);
  Json out = Json::object();
  for (IkMethod m : kMethods) {
    IkOptions o;
    o.method = m;
    int converged = 0, total = 0;
    long iterations = 0;
    for (const Finger& f : hand.fingers) {
      FingerData data(f);
      for (int t = 0; t < trials; ++t) {
        Eigen::VectorXd s(f.dofs());
        for (int c = 0; c < f.dofs(); ++c) {
          s[c] = std::uniform_real_distribution<double>(f.dof_limits_rad(c, 0), f.dof_limits_rad(c, 1))(rng);
        }
        const IkResult r = solveFingerIk(f, data, fingertipPosition(f, f.S * s), f.restDofs(), o);
        converged += r.status == IkStatus::Converged;
        iterations += r.iterations;
        ++total;
      }
    }
    const double fraction = static_cast<double>(converged) / total;
    out[toString(m)] = {{"targets", total}, {"converged_fraction", fraction},
                        {"mean_iterations", static_cast<double>(iterations) / total}};
    ctx.addFigure({std::string("ik-roundtrip-") + toString(m),
                   std::string("random reachable targets converged to 1 µm, ") + toString(m), std::nullopt, fraction,
                   "fraction", "higher", "prediction", "nominal"});
  }
  return out;
}

void handPlots(Context& ctx, const HandModel& hand, const Eigen::VectorXd& sigma) {
  Plot side, top;
  side.file = "hand_side.png";
  side.title = "THE First Hand, ball-grasp pose (1.36): side view";
  side.xlabel = "y (m)";
  side.ylabel = "z (m)";
  top.file = "hand_top.png";
  top.title = "THE First Hand, ball-grasp pose (1.36): palm view";
  top.xlabel = "x (m)";
  top.ylabel = "y (m)";
  for (const Finger& f : hand.fingers) {
    Plot::Series a, b;
    a.label = b.label = f.name;
    a.style = b.style = "-o";
    for (const auto& p : fingerPolyline(f, sigma.segment(f.dof_offset, f.dofs()))) {
      a.x.push_back(p.y());
      a.y.push_back(p.z());
      b.x.push_back(p.x());
      b.y.push_back(p.y());
    }
    side.series.push_back(a);
    top.series.push_back(b);
  }
  ctx.addPlot(side);
  ctx.addPlot(top);
}

Json runKinematics(Context& ctx) {
  const HandModel hand = loadHandModel(findModel("hands/the_first_hand.yaml").string());
  Eigen::VectorXd q_thumb(4), q_index(3);
  q_thumb << 0.1164, 1.0472, 1.5708, 1.2392;  // (1.36)
  q_index << 0.0, 0.0, 0.9599;                // (1.36): the last entry drives q3 and q4 = k q3
  Json out = Json::object();
  ctx.addRegime({"nominal", "THE First Hand as models/hands/the_first_hand.yaml gives it; exact kinematics, no noise",
                 {{"hand", "models/hands/the_first_hand.yaml"},
                  {"targets", "fingertips at q_t of (1.36), and random reachable targets"},
                  {"tolerance_m", 1e-6},
                  {"round_trip_targets_per_finger", ctx.quick() ? 100 : 1000}}});
  ctx.progress() << "  kinematics: IK of the ball-grasp targets (figs. 1.9, 1.10)\n";
  out["index"] = ikExperiment(ctx, hand, "index", q_index, "fig1.9");
  out["thumb"] = ikExperiment(ctx, hand, "thumb", q_thumb, "fig1.10");
  ctx.progress() << "  kinematics: random round trips\n";
  out["roundtrip"] = roundTrips(ctx, hand);

  Eigen::VectorXd sigma = hand.restDofs();
  sigma.segment(hand.fingers[0].dof_offset, 4) = q_thumb;
  sigma.segment(hand.fingers[1].dof_offset, 3) = q_index;
  const double move_s = servoMoveTime(hand, servoAnglesFromDofs(hand, hand.restDofs()), servoAnglesFromDofs(hand, sigma));
  out["ball_grasp_servo_move_s"] = move_s;
  out["ball_grasp_servo_rad"] = toJson(servoAnglesFromDofs(hand, sigma));
  handPlots(ctx, hand, sigma);
  return Json{{"kinematics", out}};
}

}  // namespace

Section kinematicsSection() {
  return {"kinematics", "THE First Hand: IK of the ball grasp (figs. 1.9, 1.10), round trips, tendons", runKinematics};
}

}  // namespace bioaware::reproduce
