// The closed-form fingertip IK of abduction + planar flexion fingers (fig. 1.7 generalised):
// one scalar equation |F(σ_b)| = r for the flexion pair, then two atan2 (planar_chain.hpp).
#include "bioaware/kinematics/planar_chain.hpp"

#include <cmath>

namespace bioaware::kinematics {
namespace {

/// The only non-zero entry of S's row `joint`: its column, or −1 when there is not exactly one.
int soleDof(const Finger& f, int joint, double& value) {
  int dof = -1;
  for (int c = 0; c < f.dofs(); ++c) {
    if (f.S(joint, c) == 0.0) continue;
    if (dof >= 0) return -1;
    dof = c;
    value = f.S(joint, c);
  }
  return dof;
}

/// Whether DoF column `dof` drives only joints in [lo, hi).
bool drivesOnly(const Finger& f, int dof, int lo, int hi) {
  for (int j = 0; j < f.joints(); ++j) {
    if ((j < lo || j >= hi) && f.S(j, dof) != 0.0) return false;
  }
  return true;
}

/// F(σ_b) and dF/dσ_b as complex numbers (x, y). Terms with C_j = 0 (the first link) are
/// constant: no sine for them.
void evalF(const PlanarChain& c, double sigma_b, Eigen::Vector2d& F, Eigen::Vector2d& dF) {
  F.setZero();
  dF.setZero();
  for (int j = 0; j < c.terms; ++j) {
    const std::size_t t = static_cast<std::size_t>(j);
    const double a = c.a[t], k = c.C[t];
    if (k == 0.0) {
      F += a * Eigen::Vector2d(std::cos(c.beta[t]), std::sin(c.beta[t]));
      continue;
    }
    double s, co;
    ::sincos(c.beta[t] + k * sigma_b, &s, &co);
    F += a * Eigen::Vector2d(co, s);
    dF += a * k * Eigen::Vector2d(-s, co);
  }
}

/// σ_b in [lo, hi] with |F(σ_b)|² = r2, given g = |F|² − r2 at both ends of opposite signs
/// (or zero): Newton from the secant's root, kept inside the shrinking bracket (bisection when
/// a step leaves it). `F` receives F at the root.
double refineRoot(const PlanarChain& c, double lo, double hi, double g_lo, double g_hi, double r2, Eigen::Vector2d& F) {
  double x = g_hi != g_lo ? lo + (hi - lo) * g_lo / (g_lo - g_hi) : 0.5 * (lo + hi);
  Eigen::Vector2d dF;
  for (int it = 0; it < 60; ++it) {
    evalF(c, x, F, dF);
    const double g = F.squaredNorm() - r2;
    if (g == 0.0) return x;
    if ((g < 0.0) == (g_lo < 0.0)) { lo = x; g_lo = g; } else { hi = x; }
    const double dg = 2.0 * F.dot(dF);
    double next = dg != 0.0 ? x - g / dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double moved = std::abs(next - x);
    // Quadratic convergence: a step below 1e-12 rad leaves an error far below it, and F at x
    // differs from F at next by |F'| · 1e-12 (< 1e-13 m for a finger).
    x = next;
    if (moved < 1e-12 || hi - lo < 1e-15) break;
  }
  return x;
}

/// σ = (angle / s) + k 2π/|s| within [lo, hi] (1e-12 slack, then clamped); false if none.
bool angleToDof(double angle, double s, double lo, double hi, double& sigma) {
  const double base = std::remainder(angle, 2.0 * M_PI) / s;
  const double period = 2.0 * M_PI / std::abs(s);
  for (int k : {0, -1, 1}) {
    const double v = base + k * period;
    if (v >= lo - 1e-12 && v <= hi + 1e-12) {
      sigma = std::min(std::max(v, lo), hi);
      return true;
    }
  }
  return false;
}

}  // namespace

PlanarChain analysePlanarChain(const Finger& f) {
  PlanarChain c;
  const int n = f.joints();
  if (n < 2 || n > kMaxFingerJoints) return c;
  // The longest tail of rows with parallel axes: α = 0 up to n − 2 (the last row's α only turns
  // the tip frame) and no offset d along the common axis after its first row.
  int first = n - 1;
  while (first > 0 && std::abs(f.dh[static_cast<std::size_t>(first - 1)].alpha_rad) < 1e-12 &&
         f.dh[static_cast<std::size_t>(first)].d_m == 0.0) {
    --first;
  }
  if (first > n - 2) return c;
  // Planar joints: the first on σ_a alone, the others on σ_b alone (q_j = c_j σ_b).
  double s_a = 0, c_j = 0;
  const int dof_a = soleDof(f, first, s_a);
  const int dof_b = soleDof(f, first + 1, c_j);
  if (dof_a < 0 || dof_b < 0 || dof_a == dof_b) return c;
  for (int j = first + 1; j < n; ++j) {
    if (soleDof(f, j, c_j) != dof_b) return c;
  }
  if (!drivesOnly(f, dof_a, first, first + 1) || !drivesOnly(f, dof_b, first + 1, n)) return c;
  c.first = first;
  c.dof_a = dof_a;
  c.dof_b = dof_b;
  c.s_a = s_a;
  c.prefix = first;
  // An abduction joint before the plane: any row whose α tilts the plane away from its axis
  // (sin α far from 0; the thesis's α = ±90°), driven by a DoF of its own.
  if (first > 0) {
    const int b = first - 1;
    double s_c = 0;
    const int dof_c = soleDof(f, b, s_c);
    if (std::abs(std::sin(f.dh[static_cast<std::size_t>(b)].alpha_rad)) > 0.1 && dof_c >= 0 &&
        dof_c != dof_a && dof_c != dof_b && drivesOnly(f, dof_c, b, b + 1)) {
      c.abduction = b;
      c.dof_c = dof_c;
      c.s_c = s_c;
      c.prefix = b;
    }
  }
  c.terms = n - first;
  c.plane_z = f.dh[static_cast<std::size_t>(first)].d_m;
  double beta = 0, C = 0;
  for (int j = first; j < n; ++j) {
    const std::size_t t = static_cast<std::size_t>(j - first);
    if (j > first) {
      beta += f.dh[static_cast<std::size_t>(j)].theta_offset_rad;
      C += f.S(j, dof_b);
    }
    c.a[t] = f.dh[static_cast<std::size_t>(j)].a_m;
    c.beta[t] = beta;
    c.C[t] = C;
  }
  const double lo = f.dof_limits_rad(dof_b, 0), hi = f.dof_limits_rad(dof_b, 1);
  Eigen::Vector2d F, dF;
  for (int k = 0; k <= PlanarChain::kSamples; ++k) {
    evalF(c, lo + (hi - lo) * k / PlanarChain::kSamples, F, dF);
    c.rho2[static_cast<std::size_t>(k)] = F.squaredNorm();
  }
  c.present = true;
  return c;
}

bool planarClosedForm(const Finger& f, const PlanarChain& c, const Eigen::Matrix3d& R_base,
                      const Eigen::Vector3d& p_base, const Eigen::Vector3d& target_m,
                      const FingerDofs& start, FingerDofs& sigma) {
  if (!c.present) return false;
  const Eigen::Vector3d t = R_base.transpose() * (target_m - p_base);  // in frame `prefix`
  const double lo_b = f.dof_limits_rad(c.dof_b, 0), hi_b = f.dof_limits_rad(c.dof_b, 1);
  const double off_first = f.dh[static_cast<std::size_t>(c.first)].theta_offset_rad;

  // The in-plane point (X, Y) of each abduction branch, and its abduction angle.
  struct Branch {
    double X, Y, theta;
  };
  std::array<Branch, 2> branches{};
  int nb = 0;
  if (c.abduction >= 0) {
    // A point (X, Y, Z) of the plane's frame seen in the abduction's base frame (standard DH):
    // Rz(θ) [(a + X, Y cos α − Z sin α, d + Y sin α + Z cos α)]; Rz keeps the last coordinate.
    const DhRow& r = f.dh[static_cast<std::size_t>(c.abduction)];
    const double sa = std::sin(r.alpha_rad), ca = std::cos(r.alpha_rad), Z = c.plane_z;
    const double Y = (t.z() - r.d_m - Z * ca) / sa;
    const double h = Y * ca - Z * sa;
    const double rest = t.x() * t.x() + t.y() * t.y() - h * h;
    if (rest < 0.0) return false;
    for (double sign : {1.0, -1.0}) {
      const double ax = sign * std::sqrt(rest);  // a + X
      branches[static_cast<std::size_t>(nb++)] = {ax - r.a_m, Y, std::atan2(t.y(), t.x()) - std::atan2(h, ax)};
      if (rest == 0.0) break;
    }
  } else {
    branches[static_cast<std::size_t>(nb++)] = {t.x(), t.y(), 0.0};
  }

  bool found = false;
  double best = 0.0;
  FingerDofs candidate = start;
  for (int ib = 0; ib < nb; ++ib) {
    const Branch& br = branches[static_cast<std::size_t>(ib)];
    if (c.abduction >= 0) {
      const DhRow& r = f.dh[static_cast<std::size_t>(c.abduction)];
      if (!angleToDof(br.theta - r.theta_offset_rad, c.s_c, f.dof_limits_rad(c.dof_c, 0),
                      f.dof_limits_rad(c.dof_c, 1), candidate[c.dof_c])) {
        continue;
      }
    }
    const double r2 = br.X * br.X + br.Y * br.Y;
    // Every root of |F(σ_b)|² = r² in σ_b's limits, bracketed by the table.
    for (int k = 0; k < PlanarChain::kSamples; ++k) {
      const double g0 = c.rho2[static_cast<std::size_t>(k)] - r2;
      const double g1 = c.rho2[static_cast<std::size_t>(k) + 1] - r2;
      if (g0 * g1 > 0.0 || (g1 == 0.0 && k + 1 < PlanarChain::kSamples)) continue;  // a root on a sample counts once
      const double s0 = lo_b + (hi_b - lo_b) * k / PlanarChain::kSamples;
      const double s1 = lo_b + (hi_b - lo_b) * (k + 1) / PlanarChain::kSamples;
      Eigen::Vector2d F, dF;
      double sb = s0;
      if (g0 == 0.0) {
        evalF(c, sb, F, dF);
      } else {
        sb = refineRoot(c, s0, s1, g0, g1, r2, F);
      }
      // The first planar joint turns F onto (X, Y).
      if (!angleToDof(std::atan2(br.Y, br.X) - std::atan2(F.y(), F.x()) - off_first, c.s_a,
                      f.dof_limits_rad(c.dof_a, 0), f.dof_limits_rad(c.dof_a, 1), candidate[c.dof_a])) {
        continue;
      }
      candidate[c.dof_b] = sb;
      const double dist = (candidate - start).squaredNorm();
      if (!found || dist < best) {
        found = true;
        best = dist;
        sigma = candidate;
      }
    }
  }
  return found;
}

}  // namespace bioaware::kinematics
