// Maps between soft and adaptive synergies (2.25)–(2.34).
#include "bioaware/grasp/synergy_maps.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>

#include "bioaware/core/error.hpp"

namespace bioaware::grasp {

namespace {
void checkNonzero(double x, const char* name) {
  if (!(x != 0.0) || !std::isfinite(x)) throw InputError(name, "must be a non-zero finite number, got " + showValue(x));
}
int numericalRank(const Eigen::MatrixXd& m) {
  if (m.size() == 0) return 0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const double tol = 1e-10 * std::max(1.0, svd.singularValues()(0));
  int r = 0;
  for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i) r += svd.singularValues()(i) > tol ? 1 : 0;
  return r;
}
MapResult fail(SynergyStatus status, std::string reason) {
  MapResult m;
  m.status = status;
  m.reason = std::move(reason);
  return m;
}
}  // namespace

MapResult adaptiveFromSoftForceControlled(const Eigen::Ref<const Eigen::MatrixXd>& S_hat,
                                          const Eigen::Ref<const Eigen::MatrixXd>& Ka,
                                          const Eigen::Ref<const Eigen::MatrixXd>& Q_tau, double alpha) {
  checkNonzero(alpha, "alpha");
  MapResult m;
  m.matrix = (alpha * (Ka + Q_tau) * S_hat).transpose();  // (2.27)
  return m;
}

MapResult adaptiveFromSoftPositionControlled(const Eigen::Ref<const Eigen::MatrixXd>& S_hat,
                                             const Eigen::Ref<const Eigen::MatrixXd>& Ka,
                                             const Eigen::Ref<const Eigen::MatrixXd>& Q_tau, double alpha) {
  checkNonzero(alpha, "alpha");
  const Eigen::Index ns = S_hat.cols();
  if (numericalRank(S_hat) < ns) {
    return fail(SynergyStatus::Singular, "(2.28): S_hat has rank " + std::to_string(numericalRank(S_hat)) +
                                              " < " + std::to_string(ns) + ": its synergies are not independent");
  }
  const Eigen::MatrixXd KQt = (Ka + Q_tau).transpose();
  Eigen::MatrixXd T;
  int rank = 0;
  if (!solveRegular(S_hat.transpose() * KQt * S_hat, S_hat.transpose() * KQt, T, rank)) {
    return fail(SynergyStatus::Singular, "(2.28): S_hat^T (Ka + Q_tau)^T S_hat is singular (rank " +
                                              std::to_string(rank) + " of " + std::to_string(ns) + ")");
  }
  MapResult m;
  m.matrix = T / alpha;  // R Ŝ = I/α (#σ × #σ) and range((Ka+Qτ)⁻¹Rᵀ) = range(Ŝ): (2.28) holds
  return m;
}

MapResult softFromAdaptivePositionControlled(const Eigen::Ref<const Eigen::MatrixXd>& R_hat_T,
                                             const Eigen::Ref<const Eigen::MatrixXd>& Ks,
                                             const Eigen::Ref<const Eigen::MatrixXd>& Q_tau, double beta) {
  checkNonzero(beta, "beta");
  MapResult m;
  int rank = 0;
  if (!solveRegular(Ks, beta * (Ks + Q_tau) * R_hat_T, m.matrix, rank)) {  // (2.32)
    return fail(SynergyStatus::Singular, "(2.32): Ks is singular (rank " + std::to_string(rank) + ")");
  }
  return m;
}

MapResult softFromAdaptiveForceControlled(const Eigen::Ref<const Eigen::MatrixXd>& R_hat_T,
                                          const Eigen::Ref<const Eigen::MatrixXd>& Ks,
                                          const Eigen::Ref<const Eigen::MatrixXd>& Q_tau, double beta) {
  checkNonzero(beta, "beta");
  const Eigen::Index nz = R_hat_T.cols();
  Eigen::MatrixXd A_inv;  // A⁻¹ = Ks⁻¹ (Ks + Qτ)
  int rank = 0;
  if (!solveRegular(Ks, Ks + Q_tau, A_inv, rank)) {
    return fail(SynergyStatus::Singular, "(2.18): Ks is singular (rank " + std::to_string(rank) + ")");
  }
  const Eigen::MatrixXd M = R_hat_T.transpose() * Q_tau.transpose() * A_inv * R_hat_T;
  Eigen::MatrixXd T;
  const double scale = (R_hat_T.transpose() * (Ks + Q_tau) * R_hat_T).norm();
  if (!solveRegular(M, Eigen::MatrixXd::Identity(nz, nz) / beta, T, rank, scale)) {
    return fail(SynergyStatus::Impossible,
                "(2.18): R_hat Q_tau^T A^-1 R_hat^T is singular (rank " + std::to_string(rank) + " of " +
                    std::to_string(nz) + "): the contacts' stiffness does not react to these joint motions, so "
                    "no force-controlled soft synergy fixes them");
  }
  MapResult m;
  m.matrix = A_inv * R_hat_T * T;
  return m;
}

Eigen::MatrixXd adaptiveFromSoftEqualStiffness(const Eigen::Ref<const Eigen::MatrixXd>& S,
                                               const Eigen::Ref<const Eigen::MatrixXd>& Kq, double alpha) {
  checkNonzero(alpha, "alpha");
  return (alpha * Kq * S).transpose();  // (2.33)
}

MapResult thesisCondition230(const Eigen::Ref<const Eigen::MatrixXd>& S_hat,
                             const Eigen::Ref<const Eigen::MatrixXd>& R, double alpha) {
  checkNonzero(alpha, "alpha");
  const Eigen::Index nq = S_hat.rows();
  const Eigen::MatrixXd SR = S_hat * R;
  const int rank = numericalRank(SR);
  if (rank < nq) {
    return fail(SynergyStatus::Impossible,
                "(2.30): S_hat R (" + std::to_string(nq) + "x" + std::to_string(nq) + ") has rank " +
                    std::to_string(rank) + " <= #sigma = " + std::to_string(S_hat.cols()) +
                    " < #q, so it cannot equal I/alpha");
  }
  const double err = (SR - Eigen::MatrixXd::Identity(nq, nq) / alpha).cwiseAbs().maxCoeff();
  if (err > 1e-9 * std::max(1.0, 1.0 / std::abs(alpha))) {
    return fail(SynergyStatus::Impossible, "(2.30): S_hat R differs from I/alpha by " + showValue(err));
  }
  return {};
}

MapResult thesisCondition234(const Eigen::Ref<const Eigen::MatrixXd>& R_hat_T,
                             const Eigen::Ref<const Eigen::MatrixXd>& S,
                             const Eigen::Ref<const Eigen::MatrixXd>& Q_tau, double beta) {
  checkNonzero(beta, "beta");
  const Eigen::Index nq = Q_tau.rows();
  const int rq = numericalRank(Q_tau);
  if (rq < nq) {
    return fail(SynergyStatus::Impossible, "(2.34): Q_tau has rank " + std::to_string(rq) + " < #q = " +
                                                std::to_string(nq) + ", Q_tau^-1 does not exist");
  }
  const Eigen::MatrixXd RS = R_hat_T * S.transpose();
  const int rank = numericalRank(RS);
  if (rank < nq) {
    return fail(SynergyStatus::Impossible,
                "(2.34): R_hat^T S^T has rank " + std::to_string(rank) + " <= #z = " + std::to_string(R_hat_T.cols()) +
                    " < #q, so it cannot equal the non-singular Q_tau^-1/beta");
  }
  const Eigen::MatrixXd target = Q_tau.inverse() / beta;
  const double err = (RS - target).cwiseAbs().maxCoeff();
  if (err > 1e-9 * std::max(1.0, target.cwiseAbs().maxCoeff())) {
    return fail(SynergyStatus::Impossible, "(2.34): R_hat^T S^T differs from Q_tau^-1/beta by " + showValue(err));
  }
  return {};
}

}  // namespace bioaware::grasp
