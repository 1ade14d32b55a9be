// Variable stiffness actuator models of thesis ch. 3: the common structure (3.10) with the
// AwAS explicit stiffness variator (3.31)-(3.35), the agonist-antagonist actuator (3.36)-(3.37)
// and the qbmove's agonist-antagonist sinh springs (qbrobotics' model of the device).
#pragma once

#include <Eigen/Core>
#include <string>


namespace bioaware::impedance {

enum class VsaKind { Awas, AgonistAntagonist, Qbmove };
/// "awas", "agonist_antagonist", "qbmove" (the model file's `kind`).
const char* toString(VsaKind kind);

/// Immutable VSA description (SI units). Symbols of (3.10): link I, N; position motor B1, D1;
/// stiffness (or second) motor B2, D2. Motor values are already scaled by the transmissions.
struct VsaModel {
  std::string name;
  VsaKind kind = VsaKind::Awas;
  double I_kg_m2 = 0.0;           ///< link inertia
  double N_N_m_s_per_rad = 0.0;   ///< link damping
  double B1_kg_m2 = 0.0;          ///< motor 1 inertia
  double D1_N_m_s_per_rad = 0.0;  ///< motor 1 damping
  double B2_kg_m2 = 0.0;          ///< motor 2 inertia
  double D2_N_m_s_per_rad = 0.0;  ///< motor 2 damping
  // AwAS (3.32)-(3.35)
  double k_s_N_per_m = 0.0;  ///< spring rate
  double r0_m = 0.0;         ///< lever arm at theta2 = 0
  double n_m_per_rad = 0.0;  ///< ball-screw transmission
  double r_min_m = 0.0;      ///< end stop of the lever arm: (3.34) is clamped to [r_min, r0]
  // Agonist-antagonist (3.37)
  double K_cubic_N_m_per_rad3 = 0.0;  ///< cubic spring constant
  // qbmove: Sigma = k1 sinh(a1 (q - theta1)) + k2 sinh(a2 (q - theta2)), the agonist-antagonist
  // structure of (3.36) with the device's exponential springs (models/vsa/qbmove.yaml)
  double sinh_k1_Nm = 0.0, sinh_a1_per_rad = 0.0;  ///< spring 1: torque scale, N m; rate, 1/rad
  double sinh_k2_Nm = 0.0, sinh_a2_per_rad = 0.0;  ///< spring 2
  /// Full scale of the torque sensors (spring and external), N m: sets their noise.
  double torque_full_scale_Nm = 0.0;
};

/// State of the simulated actuator: [q, dq, theta1, dtheta1, theta2, dtheta2].
using VsaState = Eigen::Matrix<double, 6, 1>;

/// AwAS lever arm (3.34) r = r0 - n theta2, held at its end stops r_min and r0.
double leverArm(const VsaModel& m, double theta2);
/// Sigma of (3.10): the elastic torque acting on the link (3.32), K1 + K2 (3.37), or the
/// qbmove's k1 sinh(a1 (q-th1)) + k2 sinh(a2 (q-th2)), N m.
double elasticTorque(const VsaModel& m, double q, double theta1, double theta2);
/// Link stiffness dSigma/dq at fixed motor angles, N m/rad: (3.33), 3K[(q-th1)^2+(q-th2)^2],
/// or a1 k1 cosh(a1 (q-th1)) + a2 k2 cosh(a2 (q-th2)).
double linkStiffness(const VsaModel& m, double q, double theta1, double theta2);
/// Time derivative of the state under motor torques tau1, tau2 and external torque tau_ext.
VsaState vsaDynamics(const VsaModel& m, const VsaState& x, double tau1, double tau2, double tau_ext);

/// The `model` map of a models/vsa/*.yaml file (loadVsaExperiment reads the whole file; the
/// text form, parseVsaModel, is in impedance/model_text.hpp).
VsaModel loadVsaModel(const std::string& path);

}  // namespace bioaware::impedance
