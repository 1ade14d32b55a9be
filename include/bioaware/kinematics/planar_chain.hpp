// The closed-form fingertip IK of a finger whose position task reduces to a planar chain of two
// parameters (fig. 1.7 generalised): the seed that lets the CLIK of ch. 1.4 start on the answer.
#pragma once

#include <Eigen/Core>
#include <array>

#include "bioaware/kinematics/hand_model.hpp"

namespace bioaware::kinematics {

/// σ of one finger (m ≤ kMaxFingerJoints), without a heap allocation.
using FingerDofs = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFingerJoints, 1>;

/// The structure the closed form needs, found once per finger (analysePlanarChain):
///   joints [0, prefix)       any rows, held at the start's σ (the palm arch of thumb and little);
///   joint  abduction         optional, a DH row with cos α = 0 (α = ±90°) driven by σ_c alone;
///   joints [first, n)        parallel axes (α = 0 up to n − 2, d = 0 after `first`): a planar
///                            chain whose first joint is s_a σ_a and whose others are c_j σ_b
///                            (the coupled pair q4 = k q3 of (1.21)–(1.22) is one such σ_b).
/// In the plane of frame `first` the tip is e^{i(θ_first)} F(σ_b) with
/// F(σ_b) = Σ_j a_j e^{i(β_j + C_j σ_b)}, so |F(σ_b)| = distance from joint `first` to the tip:
/// one scalar equation for σ_b, then σ_a and σ_c by atan2 (the law-of-cosines step of a 2R
/// arm, with the coupled distal pair folded in as in (1.16)–(1.19)).
struct PlanarChain {
  static constexpr int kSamples = 32;  ///< |F|² tabulated over σ_b's limits to bracket roots

  bool present = false;
  int prefix = 0;       ///< joints before the abduction joint (or before `first` without one)
  int abduction = -1;   ///< joint index of the abduction row, −1 if none
  int dof_c = -1;       ///< its DoF: q_abduction = s_c σ_c
  double s_c = 0;
  int first = 0;        ///< first planar joint: q_first = s_a σ_a
  int dof_a = -1, dof_b = -1;
  double s_a = 0;
  int terms = 0;        ///< planar rows first … n − 1
  std::array<double, kMaxFingerJoints> a{}, beta{}, C{};  ///< F's terms
  double plane_z = 0;   ///< d of row `first`: the plane's offset along the common axis
  std::array<double, kSamples + 1> rho2{};  ///< |F|² at lo_b + k (hi_b − lo_b) / kSamples
};

/// Finds the structure above in `finger` (present = false when it does not apply).
PlanarChain analysePlanarChain(const Finger& finger);

/// The closed-form σ that puts the fingertip on `target_m` (palm frame), its prefix DoF held at
/// `start`, every DoF within its limits, the branch (elbow, abduction sign, root of |F| = r)
/// nearest `start`. `R_base`, `p_base`: the frame before joint `prefix` (palm frame) at
/// `start`. Returns false when no branch lies within the limits or the target leaves the
/// plane's reach; the CLIK then starts from `start` as before. Allocates nothing.
bool planarClosedForm(const Finger& finger, const PlanarChain& chain, const Eigen::Matrix3d& R_base,
                      const Eigen::Vector3d& p_base, const Eigen::Vector3d& target_m,
                      const FingerDofs& start, FingerDofs& sigma);

}  // namespace bioaware::kinematics
