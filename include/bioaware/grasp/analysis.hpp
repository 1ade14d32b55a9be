// What SynGrasp users expect from a grasp: internal forces, rigid-body motions, grasp
// stiffness, manipulability ellipsoids and the quality indices built on the grasp matrix.
#pragma once

#include <Eigen/Core>

#include "bioaware/grasp/quasistatic.hpp"

namespace bioaware::grasp {

/// Orthonormal basis (columns) of range(M); singular values below tol·max(σ_max, scale)
/// dropped (`scale`: the size of M's factors, so a product that is zero up to round-off
/// has rank 0).
Eigen::MatrixXd rangeBasis(const Eigen::Ref<const Eigen::MatrixXd>& M, double tol = 1e-9, double scale = 0);
/// Orthonormal basis (columns) of ker(M).
Eigen::MatrixXd nullBasis(const Eigen::Ref<const Eigen::MatrixXd>& M, double tol = 1e-9);

/// ker(G): every internal force (c × h).
Eigen::MatrixXd internalForcesBasis(const Eigen::Ref<const Eigen::MatrixXd>& G);
/// Controllable internal forces: range(Q_f · dq_per_input) (c × k) — the contact force
/// variations the synergy inputs produce with δw = 0, which (2.2) keeps inside ker(G).
Eigen::MatrixXd controllableInternalForces(const QuasiStaticSolution& solution,
                                           const Eigen::Ref<const Eigen::MatrixXd>& dq_per_input);

/// Rigid-body motions: ker([J·N, −Gᵀ]) over (δξ, δu), where δq = N δξ (N = I for the
/// fully actuated hand, S for soft synergies): hand and object move without loading any
/// contact spring. Rows: first N.cols() for δξ, last 6 for δu.
Eigen::MatrixXd rigidBodyMotions(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                 const Eigen::Ref<const Eigen::MatrixXd>& J,
                                 const Eigen::Ref<const Eigen::MatrixXd>& N);

/// Grasp stiffness K (6 × 6), δw = K δu, with the joints held by stiffness Kq and δq
/// restricted to range(N) (N = I: soft synergies with σ fixed; N = ker R basis: adaptive
/// synergies with z fixed): K = GKcGᵀ − GKcJN (Nᵀ(Kq+Ω+JᵀKcJ)N)⁻¹ NᵀJᵀKcGᵀ.
/// Without Ω and N = I it equals G (Kc⁻¹ + J Kq⁻¹ Jᵀ)⁻¹ Gᵀ.
Eigen::MatrixXd graspStiffness(const GraspLinearization& grasp,
                               const Eigen::Ref<const Eigen::MatrixXd>& Kq,
                               const Eigen::Ref<const Eigen::MatrixXd>& N);

/// The ellipsoid {δu = M δx : ‖δx‖ ≤ 1}: semi-axes (descending) and their directions.
struct Ellipsoid {
  Eigen::VectorXd semi_axes;
  Eigen::MatrixXd axes;  ///< columns, unit
};
/// Object motion manipulability: M = Q_u · dq_per_input (6 × #inputs).
Ellipsoid manipulabilityEllipsoid(const QuasiStaticSolution& solution,
                                  const Eigen::Ref<const Eigen::MatrixXd>& dq_per_input);

/// Quality indices on G (6 × c).
struct GraspMatrixQuality {
  double min_singular_value = 0;  ///< σ_min(G) (0 when c < 6)
  double isotropy = 0;            ///< σ_min / σ_max
  double volume = 0;              ///< Π σ_i (the volume of G's ellipsoid, up to a constant)
};
GraspMatrixQuality graspMatrixQuality(const Eigen::Ref<const Eigen::MatrixXd>& G);

}  // namespace bioaware::grasp
