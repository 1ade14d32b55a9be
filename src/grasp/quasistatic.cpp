// (2.6) assembled and solved to (2.7).
#include "bioaware/grasp/quasistatic.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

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
