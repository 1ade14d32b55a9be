// Internal forces, rigid-body motions, grasp stiffness, manipulability, G's quality indices.
#include "bioaware/grasp/analysis.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <Eigen/SVD>

#include "bioaware/core/error.hpp"
#include "bioaware/grasp/synergies.hpp"

namespace bioaware::grasp {

namespace {
int rankOf(const Eigen::VectorXd& sv, double tol, double scale = 0) {
  if (sv.size() == 0) return 0;
  const double t = tol * std::max({sv(0), scale, 1e-300});
  int r = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i) r += sv(i) > t ? 1 : 0;
  return sv(0) > 0 ? r : 0;
}
}  // namespace

Eigen::MatrixXd rangeBasis(const Eigen::Ref<const Eigen::MatrixXd>& M, double tol, double scale) {
  if (M.size() == 0) return Eigen::MatrixXd(M.rows(), 0);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullU);
  return svd.matrixU().leftCols(rankOf(svd.singularValues(), tol, scale));
}

Eigen::MatrixXd nullBasis(const Eigen::Ref<const Eigen::MatrixXd>& M, double tol) {
  if (M.rows() == 0) return Eigen::MatrixXd::Identity(M.cols(), M.cols());
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
  const int r = rankOf(svd.singularValues(), tol);
  return svd.matrixV().rightCols(M.cols() - r);
}

Eigen::MatrixXd internalForcesBasis(const Eigen::Ref<const Eigen::MatrixXd>& G) { return nullBasis(G); }

Eigen::MatrixXd controllableInternalForces(const QuasiStaticSolution& s,
                                           const Eigen::Ref<const Eigen::MatrixXd>& dq_per_input) {
  return rangeBasis(s.Q_f * dq_per_input, 1e-9, s.Q_f.norm() * dq_per_input.norm());
}

Eigen::MatrixXd rigidBodyMotions(const Eigen::Ref<const Eigen::MatrixXd>& G, const Eigen::Ref<const Eigen::MatrixXd>& J,
                                 const Eigen::Ref<const Eigen::MatrixXd>& N) {
  Eigen::MatrixXd M(J.rows(), N.cols() + 6);
  M << J * N, -G.transpose();
  return nullBasis(M);
}

Eigen::MatrixXd graspStiffness(const GraspLinearization& grasp, const Eigen::Ref<const Eigen::MatrixXd>& Kq,
                               const Eigen::Ref<const Eigen::MatrixXd>& N) {
  GraspLinearization g = grasp;
  validate(g);
  const Eigen::MatrixXd KcGt = g.Kc * g.G.transpose();
  const Eigen::MatrixXd KcJN = g.Kc * g.J * N;
  const Eigen::MatrixXd joint = N.transpose() * (Kq + g.Omega + g.J.transpose() * g.Kc * g.J) * N;
  Eigen::MatrixXd X;
  int rank = 0;
  // U is the object-side derivative of Jᵀf: it adds −Nᵀ U δu to the joint equilibrium.
  const Eigen::MatrixXd rhs = N.transpose() * (g.J.transpose() * KcGt - g.U);
  if (!solveRegular(joint, rhs, X, rank)) {
    throw InputError("joint_stiffness", "N^T (Kq + Omega + J^T Kc J) N is singular: the hand has a free joint motion");
  }
  return g.G * KcGt - g.G * KcJN * X;
}

Ellipsoid manipulabilityEllipsoid(const QuasiStaticSolution& s, const Eigen::Ref<const Eigen::MatrixXd>& dq_per_input) {
  Ellipsoid e;
  const Eigen::MatrixXd M = s.Q_u * dq_per_input;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullU);
  e.semi_axes = svd.singularValues();
  e.axes = svd.matrixU().leftCols(e.semi_axes.size());
  return e;
}

GraspMatrixQuality graspMatrixQuality(const Eigen::Ref<const Eigen::MatrixXd>& G) {
  GraspMatrixQuality q;
  if (G.cols() < 6) return q;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(G);
  const Eigen::VectorXd& sv = svd.singularValues();
  q.min_singular_value = sv(5);
  q.isotropy = sv(0) > 0 ? sv(5) / sv(0) : 0.0;
  q.volume = sv.head(6).prod();
  return q;
}

}  // namespace bioaware::grasp
