// (2.6) assembled and solved to (2.7).
#include "bioaware/grasp/quasistatic.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "bioaware/core/error.hpp"
#include "check_size.hpp"
#include "small_products.hpp"

namespace bioaware::grasp {

namespace {
using detail::addProduct;
using detail::checkSize;
}  // namespace

const char* toString(QuasiStaticStatus status) {
  switch (status) {
    case QuasiStaticStatus::Ok: return "ok";
    case QuasiStaticStatus::ObjectUnderconstrained: return "object_underconstrained";
  }
  return "?";
}

void validate(GraspLinearization& g) {
  const Eigen::Index c = g.G.cols(), nq = g.J.cols();
  checkSize(g.G, 6, c, "G");
  checkSize(g.J, c, nq, "J");
  checkSize(g.Kc, c, c, "Kc");
  if (g.Omega.size() == 0) g.Omega = Eigen::MatrixXd::Zero(nq, nq);
  if (g.U.size() == 0) g.U = Eigen::MatrixXd::Zero(nq, 6);
  checkSize(g.Omega, nq, nq, "Omega");
  checkSize(g.U, nq, 6, "U");
}

Eigen::MatrixXd quasiStaticMatrix(const GraspLinearization& g) {
  const Eigen::Index c = g.G.cols(), nq = g.J.cols();
  const Eigen::Index rows = 6 + nq + c;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, 6 + nq + c + nq + 6);
  const Eigen::Index cw = 0, ct = 6, cf = 6 + nq, cq = 6 + nq + c, cu = 6 + nq + c + nq;
  // (2.2): δw + G δf = 0
  A.block(0, cw, 6, 6).setIdentity();
  A.block(0, cf, 6, c) = g.G;
  // (2.4): δτ − Jᵀ δf − Ω δq − U δu = 0
  A.block(6, ct, nq, nq).setIdentity();
  A.block(6, cf, nq, c) = -g.J.transpose();
  A.block(6, cq, nq, nq) = -g.Omega;
  A.block(6, cu, nq, 6) = -g.U;
  // (2.5): δf − Kc J δq + Kc Gᵀ δu = 0
  A.block(6 + nq, cf, c, c).setIdentity();
  A.block(6 + nq, cq, c, nq) = -g.Kc * g.J;
  A.block(6 + nq, cu, c, 6) = g.Kc * g.G.transpose();
  return A;
}

namespace {
Eigen::MatrixXd objectNullSpace(const Eigen::MatrixXd& M, int& rank) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullU);
  const double tol = 1e-10 * std::max(1.0, svd.singularValues()(0));
  rank = 0;
  for (Eigen::Index i = 0; i < 6; ++i) rank += svd.singularValues()(i) > tol ? 1 : 0;
  return svd.matrixU().rightCols(6 - rank);
}
}  // namespace

QuasiStaticSolution solveQuasiStatic(const GraspLinearization& grasp) {
  GraspLinearization g = grasp;
  validate(g);
  const Eigen::Index c = g.G.cols(), nq = g.J.cols();
  const Eigen::MatrixXd KcGt = g.Kc * g.G.transpose();  // c × 6
  const Eigen::MatrixXd KcJ = g.Kc * g.J;               // c × nq
  const Eigen::Matrix<double, 6, 6> M = g.G * KcGt;     // (2.5) into (2.2)
  // The threshold before the decomposition: its Z factor is built for the rank found then
  // (set afterwards, a matrix of rank 5 by 1e-10 but 6 by the default threshold was solved
  // with Z coefficients never computed).
  Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix<double, 6, 6>> cod(6, 6);
  cod.setThreshold(1e-10);
  cod.compute(M);
  QuasiStaticSolution s;
  Eigen::Matrix<double, 6, Eigen::Dynamic> rhs(6, 6 + nq);
  rhs << Eigen::Matrix<double, 6, 6>::Identity(), g.G * KcJ;
  const Eigen::MatrixXd X = cod.solve(rhs);  // δu = W_u δw + Q_u δq
  s.W_u = X.leftCols(6);
  s.Q_u = X.rightCols(nq);
  s.W_f = -KcGt * s.W_u;        // (2.5)
  s.Q_f = KcJ - KcGt * s.Q_u;
  s.W_tau = g.U * s.W_u + g.J.transpose() * s.W_f;            // (2.4)
  s.Q_tau = g.Omega + g.U * s.Q_u + g.J.transpose() * s.Q_f;
  s.rank = static_cast<int>(nq + c + cod.rank());
  if (cod.rank() < 6) {
    s.status = QuasiStaticStatus::ObjectUnderconstrained;
    int rank = 0;
    s.free_object_motions = objectNullSpace(M, rank);
  }
  return s;
}

QuasiStaticWorkspace::QuasiStaticWorkspace(Eigen::Index c_, Eigen::Index nq_)
    : c(c_), nq(nq_), KcGt(c_, 6), GKcJ(6, nq_), Jt(nq_, c_), cod(6, 6) {
  if (c < 1) throw InputError("G", "at least one contact component is needed");
  if (nq < 1 || nq > kMaxJoints) {
    throw InputError("J", "the workspace solve takes 1 to " + std::to_string(kMaxJoints) + " joints, got " + std::to_string(nq));
  }
  blocks.reserve(static_cast<std::size_t>(nq));
  cod.setThreshold(1e-10);
}

namespace {
/// K finite (checked before): the largest off-diagonal magnitude of each column is 0 (a
/// maximum is exact, unlike a sum, which could round a tiny entry away).
bool isDiagonal(const Eigen::MatrixXd& K) {
  const Eigen::Index n = K.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    if (j > 0 && K.col(j).head(j).cwiseAbs().maxCoeff() != 0.0) return false;
    if (j + 1 < n && K.col(j).tail(n - j - 1).cwiseAbs().maxCoeff() != 0.0) return false;
  }
  return true;
}
bool isSymmetric(const Eigen::MatrixXd& K) {
  for (Eigen::Index j = 0; j < K.cols(); ++j)
    for (Eigen::Index i = j + 1; i < K.rows(); ++i)
      if (K(i, j) != K(j, i)) return false;
  return true;
}
void sizeOutput(QuasiStaticSolution& s, Eigen::Index c, Eigen::Index nq) {
  s.W_tau.resize(nq, 6);
  s.Q_tau.resize(nq, nq);
  s.W_f.resize(c, 6);
  s.Q_f.resize(c, nq);
  s.W_u.resize(6, 6);
  s.Q_u.resize(6, nq);
}

/// checkSize, with a quick finiteness test first: Σx, in four running sums the compiler
/// vectorises, is finite when every x is (an inf or NaN entry makes it inf or NaN); only a
/// sum that is not (a bad entry, or an overflow of finite ones) takes checkSize's exact test.
void checkSizeFast(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols, const char* name) {
  if (m.rows() != rows || m.cols() != cols) checkSize(m, rows, cols, name);
  const double* x = m.data();
  const Eigen::Index n = m.size();
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  Eigen::Index i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += x[i];
    s1 += x[i + 1];
    s2 += x[i + 2];
    s3 += x[i + 3];
  }
  for (; i < n; ++i) s0 += x[i];
  if (!std::isfinite((s0 + s1) + (s2 + s3))) checkSize(m, rows, cols, name);
}

/// Groups consecutive columns of J whose nonzero rows (in J or Kc J) overlap into blocks
/// spanning the union of those rows. Exact: every nonzero lies inside its column's block, so
/// the block products below drop only zero terms. A finger's joints form one block over its
/// contact's rows; a dense J gives one block over everything (the dense products). With a
/// diagonal Kc, Kc J is zero wherever J is, and only J is scanned.
void findJointBlocks(const Eigen::MatrixXd& J, const Eigen::MatrixXd& KcJ, bool kc_diagonal,
                     std::vector<QuasiStaticWorkspace::JointBlock>& out) {
  out.clear();
  const Eigen::Index c = J.rows();
  const auto nonzero = [&](Eigen::Index i, Eigen::Index j) { return J(i, j) != 0.0 || (!kc_diagonal && KcJ(i, j) != 0.0); };
  for (Eigen::Index j = 0; j < J.cols(); ++j) {
    Eigen::Index lo = 0, hi = c;  // the column's nonzero rows lie in [lo, hi)
    while (lo < c && !nonzero(lo, j)) ++lo;
    while (hi > lo && !nonzero(hi - 1, j)) --hi;
    if (lo == hi) lo = hi = 0;  // a joint that moves no contact: an empty block
    if (!out.empty() && lo < hi) {
      QuasiStaticWorkspace::JointBlock& b = out.back();
      if (b.rows > 0 && lo < b.row + b.rows && b.row < hi) {
        const Eigen::Index end = std::max(b.row + b.rows, hi);
        b.row = std::min(b.row, lo);
        b.rows = end - b.row;
        ++b.cols;
        continue;
      }
    }
    out.push_back({j, 1, lo, hi - lo});
  }
}

/// M⁺ of the symmetric M = G Kc Gᵀ by Cholesky, when that is safe: Kc symmetric makes M
/// symmetric positive semidefinite by construction, and definite when the contacts hold the
/// object; Cholesky of a symmetric positive definite matrix is backward stable without
/// pivoting, so it is as accurate as the QR route there. It is used only when it succeeds
/// (every pivot positive) and cond₁(M) = ‖M‖₁‖M⁻¹‖₁ < 1e7: then cond₂ ≤ 6·cond₁ < 6e7, and
/// as |R_ii| ≥ σ_min and |R_00| ≤ σ_max for the column-pivoted R of the decomposition, every
/// |R_ii|/|R_00| > 1.6e-8, far above its 1e-10 rank threshold: the decomposition would find
/// rank 6 too. Otherwise (a non-symmetric Kc, a near-singular or indefinite M) false, and the
/// caller takes the complete orthogonal decomposition.
bool choleskyInverse(QuasiStaticWorkspace& ws) {
  ws.llt.compute(ws.M);
  if (ws.llt.info() != Eigen::Success) return false;
  ws.W_u.setIdentity();
  for (int j = 0; j < 6; ++j) ws.llt.solveInPlace(ws.W_u.col(j));  // column by column: unrolled fixed-size solves
  const double cond1 = ws.M.cwiseAbs().colwise().sum().maxCoeff() * ws.W_u.cwiseAbs().colwise().sum().maxCoeff();
  return cond1 < 1e7;  // false for NaN too
}
}  // namespace

void solveQuasiStatic(const GraspLinearization& g, QuasiStaticWorkspace& ws, QuasiStaticSolution& s) {
  const Eigen::Index c = ws.c, nq = ws.nq;
  checkSizeFast(g.G, 6, c, "G");
  checkSizeFast(g.J, c, nq, "J");
  checkSizeFast(g.Kc, c, c, "Kc");
  const bool has_omega = g.Omega.size() != 0, has_u = g.U.size() != 0 && !g.U.isZero(0.0);
  if (has_omega) checkSizeFast(g.Omega, nq, nq, "Omega");
  if (g.U.size() != 0) checkSizeFast(g.U, nq, 6, "U");
  sizeOutput(s, c, nq);  // no allocation once sized
  const Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>> G(g.G.data(), 6, c);
  // Kc Gᵀ, and Kc J straight into Q_f (Q_f = Kc J − Kc Gᵀ Q_u below).
  const bool kc_diagonal = isDiagonal(g.Kc);
  if (kc_diagonal) {
    ws.KcGt.noalias() = g.Kc.diagonal().asDiagonal() * G.transpose();
    s.Q_f.noalias() = g.Kc.diagonal().asDiagonal() * g.J;
  } else {
    ws.KcGt.noalias() = g.Kc * G.transpose();
    s.Q_f.noalias() = g.Kc * g.J;
  }
  const Eigen::MatrixXd& KcJ = s.Q_f;
  findJointBlocks(g.J, KcJ, kc_diagonal, ws.blocks);
  ws.M.setZero();
  addProduct(1.0, G, ws.KcGt, ws.M);  // (2.5) into (2.2): M = G Kc Gᵀ
  // δu = W_u δw + Q_u δq with W_u = M⁺ and Q_u = M⁺ G Kc J: M⁺ computed once (6 columns of
  // I) and reused.
  const bool cholesky = (kc_diagonal || isSymmetric(g.Kc)) && choleskyInverse(ws);
  if (!cholesky) {
    ws.cod.compute(ws.M);
    ws.W_u = ws.cod.solve(Eigen::Matrix<double, 6, 6>::Identity());
  }
  // G Kc J block by block: a joint's column of Kc J is zero outside its block's rows.
  ws.GKcJ.setZero();
  for (const QuasiStaticWorkspace::JointBlock& b : ws.blocks) {
    if (b.rows == 0) continue;  // a joint that moves no contact adds nothing
    addProduct(1.0, G.middleCols(b.row, b.rows), KcJ.block(b.row, b.col, b.rows, b.cols), ws.GKcJ.middleCols(b.col, b.cols));
  }
  s.W_u = ws.W_u;
  s.Q_u.setZero();
  addProduct<6>(1.0, ws.W_u, ws.GKcJ, s.Q_u);
  // (2.5): W_f = −Kc Gᵀ W_u, Q_f = Kc J − Kc Gᵀ Q_u.
  s.W_f.setZero();
  addProduct<6>(-1.0, ws.KcGt, ws.W_u, s.W_f);
  addProduct<6>(-1.0, ws.KcGt, s.Q_u, s.Q_f);
  // (2.4): W_tau = U W_u + Jᵀ W_f, Q_tau = Ω + U Q_u + Jᵀ Q_f, Jᵀ block by block (the rows of
  // Jᵀ of a block's joints are zero outside its contact rows).
  s.W_tau.setZero();
  if (has_omega) s.Q_tau = g.Omega;
  else s.Q_tau.setZero();
  if (has_u) {
    addProduct<6>(1.0, g.U, ws.W_u, s.W_tau);
    addProduct<6>(1.0, g.U, s.Q_u, s.Q_tau);
  }
  ws.Jt = g.J.transpose();
  for (const QuasiStaticWorkspace::JointBlock& b : ws.blocks) {
    if (b.rows == 0) continue;
    const auto Jt = ws.Jt.block(b.col, b.row, b.cols, b.rows);
    addProduct(1.0, Jt, s.W_f.middleRows(b.row, b.rows), s.W_tau.middleRows(b.col, b.cols));
    addProduct(1.0, Jt, s.Q_f.middleRows(b.row, b.rows), s.Q_tau.middleRows(b.col, b.cols));
  }
  const Eigen::Index rank = cholesky ? 6 : ws.cod.rank();
  s.rank = static_cast<int>(nq + c + rank);
  if (rank < 6) {
    s.status = QuasiStaticStatus::ObjectUnderconstrained;
    int r = 0;
    s.free_object_motions = objectNullSpace(ws.M, r);
  } else {
    s.status = QuasiStaticStatus::Ok;
    s.free_object_motions.resize(0, 0);
  }
}

QuasiStaticSolution solveQuasiStaticDense(const GraspLinearization& grasp) {
  GraspLinearization g = grasp;
  validate(g);
  const Eigen::Index c = g.G.cols(), nq = g.J.cols();
  const Eigen::MatrixXd A = quasiStaticMatrix(g);
  const Eigen::Index nd = nq + c + 6;  // dependent unknowns (δτ, δf, δu)
  Eigen::MatrixXd A_dep(A.rows(), nd), A_free(A.rows(), 6 + nq);
  A_dep << A.middleCols(6, nq + c), A.rightCols(6);
  A_free << A.leftCols(6), A.middleCols(6 + nq + c, nq);

  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A_dep.rows(), A_dep.cols());
  cod.setThreshold(1e-12);  // before compute, as above
  cod.compute(A_dep);
  const Eigen::MatrixXd X = cod.solve(-A_free);  // δy_dep = X [δw; δq]

  QuasiStaticSolution s;
  s.rank = static_cast<int>(cod.rank());
  s.W_tau = X.block(0, 0, nq, 6);
  s.Q_tau = X.block(0, 6, nq, nq);
  s.W_f = X.block(nq, 0, c, 6);
  s.Q_f = X.block(nq, 6, c, nq);
  s.W_u = X.block(nq + c, 0, 6, 6);
  s.Q_u = X.block(nq + c, 6, 6, nq);
  if (s.rank < nd) {
    s.status = QuasiStaticStatus::ObjectUnderconstrained;
    // δu the contacts cannot feel: the null space of G Kc Gᵀ.
    int rank = 0;
    s.free_object_motions = objectNullSpace(g.G * g.Kc * g.G.transpose(), rank);
  }
  return s;
}

}  // namespace bioaware::grasp
