// Damped-least-squares position IK on kinematic trees (the DH fingers' CLIK of ch. 1.4 for any
// link): Newton steps of (1.12) with Chiaverini's variable damping, limits as an active set.
#include "bioaware/kinematics/tree_ik.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "bioaware/core/error.hpp"

namespace bioaware::kinematics {
namespace {

/// The k-th point of the Halton sequence in base b (deterministic restarts).
double halton(int k, int b) {
  double f = 1, r = 0;
  for (int i = k; i > 0; i /= b) {
    f /= b;
    r += f * (i % b);
  }
  return r;
}

struct Problem {
  const KinematicTree& tree;
  TreeData& data;
  int link;
  Eigen::Vector3d p_L, target;
  std::vector<int> vars;  ///< coordinates that move the link
  Eigen::MatrixX2d limits;
  Eigen::MatrixXd Jp;     ///< 3 × nq scratch

  double error(const Eigen::VectorXd& q, Eigen::Vector3d& e) {
    treeForwardKinematics(tree, data, q);
    e = target - treePoint(data, link, p_L);
    return e.norm();
  }
};

Eigen::VectorXd clampToLimits(const Problem& p, Eigen::VectorXd q) {
  for (int c : p.vars) q[c] = std::clamp(q[c], p.limits(c, 0), p.limits(c, 1));
  return q;
}

struct StartResult {
  Eigen::VectorXd q;
  double error = 0;
  int iterations = 0;
  bool stalled = false, improving = false;
};

StartResult runStart(Problem& p, Eigen::VectorXd q, const IkOptions& o, std::vector<double>* history) {
  StartResult r;
  Eigen::Vector3d e;
  double err = p.error(q, e);
  double last_err = err;
  const int m = static_cast<int>(p.vars.size());
  for (int it = 0; it < o.max_iterations && err > o.tolerance_m; ++it) {
    if (history) history->push_back(err);
    treePositionJacobian(p.tree, p.data, p.link, p.p_L, p.Jp);
    Eigen::Matrix<double, 3, Eigen::Dynamic> A(3, m);
    std::vector<bool> locked(static_cast<std::size_t>(m), false);
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(m);
    // Active set: a variable at a limit that the step pushes further out is locked, then the step recomputed.
    for (int pass = 0; pass <= m; ++pass) {
      for (int k = 0; k < m; ++k) A.col(k) = locked[static_cast<std::size_t>(k)] ? Eigen::Vector3d::Zero() : Eigen::Vector3d(p.Jp.col(p.vars[static_cast<std::size_t>(k)]));
      const Eigen::Matrix3d M = A * A.transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
      const double s_min = std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
      double lambda2 = 0;
      if (s_min < o.dls_epsilon_m) {
        const double ratio = s_min / o.dls_epsilon_m;
        lambda2 = (1 - ratio * ratio) * o.dls_lambda_max_m * o.dls_lambda_max_m * std::min(1.0, err / o.dls_fade_error_m);
      }
      const Eigen::Matrix3d W = M + std::max(lambda2, 1e-18) * Eigen::Matrix3d::Identity();
      dq = A.transpose() * W.ldlt().solve(e);
      bool changed = false;
      for (int k = 0; k < m; ++k) {
        const int c = p.vars[static_cast<std::size_t>(k)];
        if (locked[static_cast<std::size_t>(k)]) continue;
        if ((q[c] <= p.limits(c, 0) && dq[k] < 0) || (q[c] >= p.limits(c, 1) && dq[k] > 0)) {
          locked[static_cast<std::size_t>(k)] = true;
          changed = true;
        }
      }
      if (!changed) break;
    }
    // Line search: halve the step until the error drops.
    double alpha = 1;
    bool improved = false;
    Eigen::VectorXd trial = q;
    for (int h = 0; h < 30; ++h, alpha *= 0.5) {
      trial = q;
      for (int k = 0; k < m; ++k) trial[p.vars[static_cast<std::size_t>(k)]] += alpha * dq[k];
      trial = clampToLimits(p, trial);
      Eigen::Vector3d e_trial;
      const double err_trial = p.error(trial, e_trial);
      if (err_trial < err) {
        q = trial;
        e = e_trial;
        last_err = err;
        err = err_trial;
        improved = true;
        break;
      }
    }
    ++r.iterations;
    if (!improved) {
      r.stalled = true;
      break;
    }
  }
  if (history) history->push_back(err);
  p.error(q, e);
  r.q = q;
  r.error = err;
  r.improving = err > o.tolerance_m && !r.stalled && err < 0.99 * last_err;
  return r;
}

}  // namespace

TreeIkResult solveTreeIk(const KinematicTree& tree, TreeData& data, int link, const Eigen::Vector3d& p_L,
                         const Eigen::Vector3d& target_m, const Eigen::Ref<const Eigen::VectorXd>& q_start,
                         const IkOptions& o) {
  if (q_start.size() != tree.nq) {
    throw InputError("start", "expected " + std::to_string(tree.nq) + " joint values, got " + std::to_string(q_start.size()));
  }
  if (link < 0 || link >= static_cast<int>(tree.links.size())) throw InputError("link", "index out of range");
  Problem p{tree, data, link, p_L, target_m, {}, tree.coordinateLimits(), Eigen::MatrixXd::Zero(3, tree.nq)};
  for (int l = link; l > 0; l = tree.links[static_cast<std::size_t>(l)].parent) {
    const int c = tree.links[static_cast<std::size_t>(l)].joint.coordinate;
    if (c >= 0 && std::find(p.vars.begin(), p.vars.end(), c) == p.vars.end()) p.vars.push_back(c);
  }
  std::sort(p.vars.begin(), p.vars.end());
  TreeIkResult result;
  std::vector<double>* history = o.record_history ? &result.error_history_m : nullptr;
  StartResult best;
  best.error = std::numeric_limits<double>::infinity();
  bool any_improving = false;
  for (int s = 0; s <= o.restarts; ++s) {
    Eigen::VectorXd q0 = q_start;
    if (s > 0) {
      // Deterministic restarts: the middle of the box, then a Halton sequence over it (±π for
      // an unlimited revolute, ±0.1 m for an unlimited prismatic).
      for (std::size_t k = 0; k < p.vars.size(); ++k) {
        const int c = p.vars[k];
        const bool prismatic = tree.links[static_cast<std::size_t>(tree.coordinate_links[static_cast<std::size_t>(c)])].joint.type == JointType::Prismatic;
        const double span = prismatic ? 0.1 : M_PI;
        const double lo = std::isfinite(p.limits(c, 0)) ? p.limits(c, 0) : -span;
        const double hi = std::isfinite(p.limits(c, 1)) ? p.limits(c, 1) : span;
        static const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
        const double u = s == 1 ? 0.5 : halton(s - 1, primes[k % 12]);
        q0[c] = lo + u * (hi - lo);
      }
    }
    const StartResult r = runStart(p, clampToLimits(p, q0), o, history);
    result.iterations += r.iterations;
    result.starts = s + 1;
    any_improving |= r.improving;
    if (r.error < best.error) best = r;
    if (best.error <= o.tolerance_m) break;
    if (!r.stalled) break;  // the budget ran out while improving: no restart
  }
  result.q = best.q;
  Eigen::Vector3d e;
  result.residual_m = p.error(best.q, e);
  result.position_m = treePoint(data, link, p_L);
  result.status = result.residual_m <= o.tolerance_m ? IkStatus::Converged
                  : any_improving                    ? IkStatus::MaxIterations
                                                     : IkStatus::Unreachable;
  return result;
}

}  // namespace bioaware::kinematics
