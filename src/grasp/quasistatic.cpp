// (2.6) assembled and solved to (2.7).
#include "bioaware/grasp/quasistatic.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>

#include "bioaware/core/error.hpp"
#include "check_size.hpp"

namespace bioaware::grasp {

namespace {
using detail::checkSize;
}  // namespace

const char* toString(QuasiStaticStatus status) {
  switch (status) {
    case QuasiStaticStatus::kOk: return "ok";
    case QuasiStaticStatus::kObjectUnderconstrained: return "object_underconstrained";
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
  Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix<double, 6, 6>> cod(M);
  cod.setThreshold(1e-10);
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
    s.status = QuasiStaticStatus::kObjectUnderconstrained;
    int rank = 0;
    s.free_object_motions = objectNullSpace(M, rank);
  }
  return s;
}

QuasiStaticWorkspace::QuasiStaticWorkspace(Eigen::Index c_, Eigen::Index nq_)
    : c(c_), nq(nq_), KcGt(c_, 6), KcJ(c_, nq_), cod(6, 6) {
  if (c < 1) throw InputError("G", "at least one contact component is needed");
  if (nq < 1 || nq > kMaxJoints) {
    throw InputError("J", "the workspace solve takes 1 to " + std::to_string(kMaxJoints) + " joints, got " + std::to_string(nq));
  }
  rhs.resize(6, 6 + nq);
  X.resize(6, 6 + nq);
  Y.resize(c, 6 + nq);
  Z.resize(nq, 6 + nq);
  cod.setThreshold(1e-10);
}

namespace {
bool isDiagonal(const Eigen::MatrixXd& K) {
  for (Eigen::Index j = 0; j < K.cols(); ++j)
    for (Eigen::Index i = 0; i < K.rows(); ++i)
      if (i != j && K(i, j) != 0.0) return false;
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
}  // namespace

namespace {
/// checkSize with a vectorised finiteness test: Σ (x − x) is 0 when every x is finite, NaN otherwise.
void checkSizeFast(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols, const char* name) {
  if (m.rows() != rows || m.cols() != cols || !std::isfinite((m.array() - m.array()).sum())) checkSize(m, rows, cols, name);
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
  if (isDiagonal(g.Kc)) {
    ws.KcGt.noalias() = g.Kc.diagonal().asDiagonal() * g.G.transpose();
    ws.KcJ.noalias() = g.Kc.diagonal().asDiagonal() * g.J;
  } else {
    ws.KcGt.noalias() = g.Kc * g.G.transpose();
    ws.KcJ.noalias() = g.Kc * g.J;
  }
  ws.M.noalias() = g.G * ws.KcGt;  // (2.5) into (2.2)
  ws.cod.compute(ws.M);
  // δu = W_u δw + Q_u δq: the factorisation applied once, to the 6 columns of I (W_u = M⁺),
  // and reused for Q_u = M⁺ G Kc J. X = [W_u Q_u].
  ws.X.leftCols<6>() = ws.cod.solve(Eigen::Matrix<double, 6, 6>::Identity());
  ws.rhs.rightCols(nq).noalias() = g.G * ws.KcJ;
  ws.X.rightCols(nq).noalias() = ws.X.leftCols<6>() * ws.rhs.rightCols(nq);
  // (2.5) for both blocks in one product: Y = [W_f Q_f] = [0 KcJ] − Kc Gᵀ X.
  ws.Y.leftCols<6>().setZero();
  ws.Y.rightCols(nq) = ws.KcJ;
  ws.Y.noalias() -= ws.KcGt * ws.X;
  // (2.4) likewise: Z = [W_tau Q_tau] = [0 Ω] + U X + Jᵀ Y.
  ws.Z.leftCols<6>().setZero();
  if (has_omega) ws.Z.rightCols(nq) = g.Omega;
  else ws.Z.rightCols(nq).setZero();
  if (has_u) ws.Z.noalias() += g.U * ws.X;
  ws.Z.noalias() += g.J.transpose() * ws.Y;
  s.W_u = ws.X.leftCols<6>();
  s.Q_u = ws.X.rightCols(nq);
  s.W_f = ws.Y.leftCols<6>();
  s.Q_f = ws.Y.rightCols(nq);
  s.W_tau = ws.Z.leftCols<6>();
  s.Q_tau = ws.Z.rightCols(nq);
  s.rank = static_cast<int>(nq + c + ws.cod.rank());
  if (ws.cod.rank() < 6) {
    s.status = QuasiStaticStatus::kObjectUnderconstrained;
    int rank = 0;
    s.free_object_motions = objectNullSpace(ws.M, rank);
  } else {
    s.status = QuasiStaticStatus::kOk;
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

  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A_dep);
  cod.setThreshold(1e-12);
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
    s.status = QuasiStaticStatus::kObjectUnderconstrained;
    // δu the contacts cannot feel: the null space of G Kc Gᵀ.
    int rank = 0;
    s.free_object_motions = objectNullSpace(g.G * g.Kc * g.G.transpose(), rank);
  }
  return s;
}

}  // namespace bioaware::grasp
