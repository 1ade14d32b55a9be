// Soft (2.14)–(2.18) and adaptive (2.22)–(2.24) synergy control of a grasp.
#include "bioaware/grasp/synergies.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <utility>

#include "bioaware/core/error.hpp"

namespace bioaware::grasp {

namespace {
void checkShapes(const Eigen::Ref<const Eigen::MatrixXd>& Q_tau, const Eigen::Ref<const Eigen::MatrixXd>& K,
                 Eigen::Index synergy_rows, Eigen::Index synergy_q, const char* kname, const char* sname) {
  const Eigen::Index nq = Q_tau.rows();
  if (Q_tau.cols() != nq) throw InputError("Q_tau", "must be square");
  if (K.rows() != nq || K.cols() != nq) {
    throw InputError(kname, "expected " + std::to_string(nq) + "x" + std::to_string(nq) + ", got " +
                                std::to_string(K.rows()) + "x" + std::to_string(K.cols()));
  }
  if (synergy_q != nq) {
    throw InputError(sname, "must have " + std::to_string(nq) + " joint entries per synergy, got " +
                                std::to_string(synergy_q) + " (" + std::to_string(synergy_rows) +
                                " synergies)");
  }
}

SynergyMap singular(const std::string& equation, const std::string& matrix, int rank, Eigen::Index n) {
  SynergyMap m;
  m.status = SynergyStatus::Singular;
  m.reason = equation + ": " + matrix + " is singular (rank " + std::to_string(rank) + " of " +
             std::to_string(n) + ")";
  return m;
}
}  // namespace

const char* toString(SynergyStatus status) {
  switch (status) {
    case SynergyStatus::Ok: return "ok";
    case SynergyStatus::Singular: return "singular";
    case SynergyStatus::Impossible: return "impossible";
  }
  return "?";
}

bool solveRegular(const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::MatrixXd>& B,
                  Eigen::MatrixXd& x, int& rank, double scale) {
  if (scale > 0 && M.norm() < 1e-10 * scale) {
    rank = 0;
    return false;
  }
  // Fast path: partial pivoting with a condition estimate; the rank-revealing full-pivot LU
  // only when the matrix looks singular.
  Eigen::PartialPivLU<Eigen::MatrixXd> plu(M);
  if (M.size() > 0 && M.allFinite() && plu.rcond() > 1e-12) {
    rank = static_cast<int>(M.rows());
    x = plu.solve(B);
    return true;
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
  lu.setThreshold(1e-11);
  rank = static_cast<int>(lu.rank());
  if (!lu.isInvertible()) return false;
  x = lu.solve(B);
  return true;
}

SynergyMap softPositionMap(const Eigen::Ref<const Eigen::MatrixXd>& Q_tau, const Eigen::Ref<const Eigen::MatrixXd>& Ks,
                           const Eigen::Ref<const Eigen::MatrixXd>& S) {
  checkShapes(Q_tau, Ks, S.cols(), S.rows(), "Ks", "S");
  SynergyMap m;
  int rank = 0;
  if (!solveRegular(Ks + Q_tau, Ks * S, m.dq_per_input, rank)) {  // (2.14)
    return singular("(2.14)", "Ks + Q_tau", rank, Q_tau.rows());
  }
  m.force_per_position = S.transpose() * Q_tau * m.dq_per_input;  // (2.16)
  return m;
}

SynergyMap softForceMap(const Eigen::Ref<const Eigen::MatrixXd>& Q_tau, const Eigen::Ref<const Eigen::MatrixXd>& Ks,
                        const Eigen::Ref<const Eigen::MatrixXd>& S) {
  SynergyMap pos = softPositionMap(Q_tau, Ks, S);
  if (!pos.ok()) return pos;
  SynergyMap m;
  int rank = 0;
  Eigen::MatrixXd sigma_per_eps;  // (2.17)
  const Eigen::Index ns = S.cols();
  const double scale = (S.transpose() * Ks * S).norm();
  if (!solveRegular(pos.force_per_position, Eigen::MatrixXd::Identity(ns, ns), sigma_per_eps, rank, scale)) {
    SynergyMap bad = singular("(2.17)", "S^T Q_tau (Ks + Q_tau)^-1 Ks S", rank, ns);
    bad.reason += ": these synergies meet no contact stiffness, so a synergy force does not fix their position";
    return bad;
  }
  m.dq_per_input = pos.dq_per_input * sigma_per_eps;  // (2.18)
  m.force_per_position = sigma_per_eps;
  return m;
}

SynergyMap adaptiveForceMap(const Eigen::Ref<const Eigen::MatrixXd>& Q_tau, const Eigen::Ref<const Eigen::MatrixXd>& Ka,
                            const Eigen::Ref<const Eigen::MatrixXd>& R) {
  checkShapes(Q_tau, Ka, R.rows(), R.cols(), "Ka", "R");
  SynergyMap m;
  int rank = 0;
  if (!solveRegular(Ka + Q_tau, R.transpose(), m.dq_per_input, rank)) {  // (2.22)
    return singular("(2.22)", "Ka + Q_tau", rank, Q_tau.rows());
  }
  const Eigen::MatrixXd z_per_eta = R * m.dq_per_input;  // (2.19) with (2.22)
  Eigen::MatrixXd eta_per_z;
  if (!solveRegular(z_per_eta, Eigen::MatrixXd::Identity(R.rows(), R.rows()), eta_per_z, rank)) {
    return singular("(2.23)", "R (Ka + Q_tau)^-1 R^T", rank, R.rows());
  }
  m.force_per_position = z_per_eta;  // δz per δη
  return m;
}

SynergyMap adaptivePositionMap(const Eigen::Ref<const Eigen::MatrixXd>& Q_tau,
                               const Eigen::Ref<const Eigen::MatrixXd>& Ka,
                               const Eigen::Ref<const Eigen::MatrixXd>& R) {
  SynergyMap force = adaptiveForceMap(Q_tau, Ka, R);
  if (!force.ok()) return force;
  SynergyMap m;
  int rank = 0;
  const Eigen::Index nz = R.rows();
  solveRegular(force.force_per_position, Eigen::MatrixXd::Identity(nz, nz), m.force_per_position, rank);  // (2.23)
  m.dq_per_input = force.dq_per_input * m.force_per_position;  // (2.24)
  return m;
}

SoftPositionWorkspace::SoftPositionWorkspace(Eigen::Index n) : K(n, n), rhs(n), S_dsigma(n), pivots(n) {}

namespace {
/// Column k below the pivot divided by the pivot (L's column k).
void scaleBelowPivot(double* __restrict l, Eigen::Index m, double pivot) {
  if (std::abs(pivot) >= std::numeric_limits<double>::min()) {  // as LAPACK's dgetf2: 1/pivot is finite
    const double inv = 1.0 / pivot;
    for (Eigen::Index i = 0; i < m; ++i) l[i] *= inv;
  } else {
    for (Eigen::Index i = 0; i < m; ++i) l[i] /= pivot;
  }
}

/// t[i] −= l0[i]·u0 and t[i] −= l0[i]·u0 + l1[i]·u1 (restrict-qualified parameters: vectorised
/// without run-time alias checks, which would cost more than the work at these lengths).
void rank1Update(Eigen::Index m, double* __restrict t, const double* __restrict l0, double u0) {
  for (Eigen::Index i = 0; i < m; ++i) t[i] -= l0[i] * u0;
}
void rank2Update(Eigen::Index m, double* __restrict t, const double* __restrict l0, const double* __restrict l1, double u0,
                 double u1) {
  for (Eigen::Index i = 0; i < m; ++i) t[i] -= l0[i] * u0 + l1[i] * u1;
}

/// Swaps the largest remaining entry of column k in magnitude (the first of equals) into row
/// k, exchanging whole rows; returns its row.
Eigen::Index pivotRow(Eigen::MatrixXd& A, Eigen::Index k) {
  const Eigen::Index n = A.rows(), ld = A.outerStride();
  double* a = A.data();
  const double* col = a + k * ld;
  Eigen::Index p = k;
  double best = std::abs(col[k]);
  for (Eigen::Index i = k + 1; i < n; ++i) {
    const double v = std::abs(col[i]);
    if (v > best) {
      best = v;
      p = i;
    }
  }
  if (p != k)
    for (Eigen::Index j = 0; j < A.cols(); ++j) std::swap(a[j * ld + k], a[j * ld + p]);
  return p;
}

/// A = P⁻¹ L U in place (L unit lower, U upper over A) by Gaussian elimination with partial
/// pivoting: at step k the largest remaining entry of column k in magnitude is swapped into
/// the pivot row, then the trailing block gets the rank-1 update. PartialPivLU's unblocked
/// kernel, with the updates of two steps applied in one pass over the trailing block (step
/// k+1's pivot column is updated and pivoted first, as in a blocked LU with blocks of 2),
/// in plain loops: at a hand's size Eigen's outer-product dispatch costs more than the
/// arithmetic. A zero pivot has a zero column below it: nothing to eliminate there.
void luInPlace(Eigen::MatrixXd& A, Eigen::VectorXi& piv) {
  const Eigen::Index n = A.rows(), ld = A.outerStride();
  double* a = A.data();
  Eigen::Index k = 0;
  for (; k + 1 < n; k += 2) {
    piv(k) = static_cast<int>(pivotRow(A, k));
    double* lk = a + k * ld + k + 1;  // rows k+1.. of column k
    const double dk = A(k, k);
    if (dk != 0.0) scaleBelowPivot(lk, n - k - 1, dk);
    double* ck1 = a + (k + 1) * ld + k + 1;  // column k+1 from row k+1: step k's update
    rank1Update(n - k - 1, ck1, lk, a[(k + 1) * ld + k]);
    piv(k + 1) = static_cast<int>(pivotRow(A, k + 1));
    const Eigen::Index m = n - k - 2;  // rows below step k+1's pivot
    if (m == 0) break;
    double* lk1 = a + (k + 1) * ld + k + 2;
    const double dk1 = A(k + 1, k + 1);
    if (dk1 != 0.0) scaleBelowPivot(lk1, m, dk1);
    const double lkk1 = lk[0];  // L(k+1, k) after step k+1's row swap
    for (Eigen::Index j = k + 2; j < n; ++j) {
      double* cj = a + j * ld;
      const double u0 = cj[k];
      const double u1 = cj[k + 1] - lkk1 * u0;  // U(k+1, j): step k's update of row k+1
      cj[k + 1] = u1;
      rank2Update(m, cj + k + 2, lk + 1, lk1, u0, u1);  // L(k+2.., k), L(k+2.., k+1)
    }
  }
  if (k + 1 == n) piv(k) = static_cast<int>(k);  // odd n: the last pivot is what is left
}
/// x ← A⁻¹ x from luInPlace's factors: the row exchanges, then forward substitution with L
/// and back substitution with U, column by column.
void luSolveInPlace(const Eigen::MatrixXd& LU, const Eigen::VectorXi& piv, Eigen::VectorXd& x) {
  const Eigen::Index n = LU.rows(), ld = LU.outerStride();
  const double* a = LU.data();
  double* v = x.data();
  for (Eigen::Index k = 0; k < n; ++k) std::swap(v[k], v[piv(k)]);
  for (Eigen::Index k = 0; k + 1 < n; ++k) rank1Update(n - k - 1, v + k + 1, a + k * ld + k + 1, v[k]);
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    v[k] /= a[k * ld + k];
    rank1Update(k, v, a + k * ld, v[k]);
  }
}
}  // namespace

SynergyStatus softPositionResponse(const Eigen::Ref<const Eigen::MatrixXd>& Q_tau, const Eigen::Ref<const Eigen::MatrixXd>& Ks,
                                   const Eigen::Ref<const Eigen::MatrixXd>& S, const Eigen::Ref<const Eigen::VectorXd>& dsigma,
                                   SoftPositionWorkspace& ws, Eigen::VectorXd& dq) {
  const Eigen::Index nq = Q_tau.rows();
  if (ws.K.rows() != nq || S.cols() != dsigma.size() || Ks.rows() != nq || Ks.cols() != nq || S.rows() != nq) {
    checkShapes(Q_tau, Ks, S.cols(), S.rows(), "Ks", "S");
    if (S.cols() != dsigma.size()) {
      throw InputError("input", "expected " + std::to_string(S.cols()) + " synergy inputs, got " + std::to_string(dsigma.size()));
    }
    throw InputError("workspace", "sized for " + std::to_string(ws.K.rows()) + " joints, the grasp has " + std::to_string(nq));
  }
  if (Ks.outerStride() == nq && Q_tau.outerStride() == nq) {  // contiguous: one linear, vectorised pass
    Eigen::Map<Eigen::ArrayXd>(ws.K.data(), nq * nq) =
        Eigen::Map<const Eigen::ArrayXd>(Ks.data(), nq * nq) + Eigen::Map<const Eigen::ArrayXd>(Q_tau.data(), nq * nq);
  } else {
    ws.K = Ks + Q_tau;
  }
  ws.S_dsigma.noalias() = S * dsigma;
  ws.rhs.noalias() = Ks * ws.S_dsigma;
  const bool finite = std::isfinite((ws.K.array() - ws.K.array()).sum());  // Σ (x − x): NaN unless all finite
  luInPlace(ws.K, ws.pivots);
  const auto d = ws.K.diagonal().cwiseAbs();
  const double lo = d.minCoeff(), hi = d.maxCoeff();
  if (finite && hi > 0 && lo > 1e-6 * hi) {
    dq = ws.rhs;
    luSolveInPlace(ws.K, ws.pivots, dq);  // (2.14)
    return SynergyStatus::Ok;
  }
  const SynergyMap m = softPositionMap(Q_tau, Ks, S);
  if (m.ok()) dq = m.dq_per_input * dsigma;
  return m.status;
}

void graspResponse(const QuasiStaticSolution& s, const Eigen::Ref<const Eigen::VectorXd>& dq,
                   const Eigen::Ref<const Eigen::VectorXd>& dw, GraspResponse& r) {
  r.dq = dq;
  r.dtau.noalias() = s.Q_tau * dq;  // (2.7)
  r.dtau.noalias() += s.W_tau * dw;
  r.df.noalias() = s.Q_f * dq;
  r.df.noalias() += s.W_f * dw;
  r.du.noalias() = s.Q_u * dq;
  r.du.noalias() += s.W_u * dw;
}

GraspResponse graspResponse(const QuasiStaticSolution& s, const Eigen::Ref<const Eigen::VectorXd>& dq,
                            const Eigen::Ref<const Eigen::VectorXd>& dw) {
  GraspResponse r;
  r.dq = dq;
  r.dtau = s.Q_tau * dq + s.W_tau * dw;  // (2.7)
  r.df = s.Q_f * dq + s.W_f * dw;
  r.du = s.Q_u * dq + s.W_u * dw;
  return r;
}

}  // namespace bioaware::grasp
