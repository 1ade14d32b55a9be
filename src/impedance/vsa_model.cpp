// VSA dynamics: AwAS (3.31)-(3.35), agonist-antagonist with cubic springs (3.36)-(3.37), and
// the qbmove's agonist-antagonist sinh springs in the same structure.
#include "bioaware/impedance/vsa_model.hpp"

#include <cmath>

#include "bioaware/core/error.hpp"
#include "bioaware/core/yaml.hpp"
#include "model_yaml.hpp"

namespace bioaware::impedance {

const char* toString(VsaKind kind) {
  switch (kind) {
    case VsaKind::Awas: return "awas";
    case VsaKind::AgonistAntagonist: return "agonist_antagonist";
    case VsaKind::Qbmove: return "qbmove";
  }
  return "?";
}

namespace {

/// The qbmove's two spring torques k_i sinh(a_i (q - theta_i)), N m: the first and second
/// terms of its Sigma, the loads of its motors as K1, K2 are in (3.36).
void qbmoveSpringTorques(const VsaModel& m, double q, double theta1, double theta2, double& K1, double& K2) {
  K1 = m.sinh_k1_Nm * std::sinh(m.sinh_a1_per_rad * (q - theta1));
  K2 = m.sinh_k2_Nm * std::sinh(m.sinh_a2_per_rad * (q - theta2));
}

}  // namespace

double leverArm(const VsaModel& m, double theta2) {
  const double r = m.r0_m - m.n_m_per_rad * theta2;  // (3.34)
  return r < m.r_min_m ? m.r_min_m : (r > m.r0_m ? m.r0_m : r);
}

double elasticTorque(const VsaModel& m, double q, double theta1, double theta2) {
  if (m.kind == VsaKind::Awas) {
    const double r = leverArm(m, theta2);  // (3.34)
    const double theta_s = q - theta1;
    return m.k_s_N_per_m * r * r * std::sin(2.0 * theta_s);  // (3.32)
  }
  if (m.kind == VsaKind::Qbmove) {
    double K1, K2;
    qbmoveSpringTorques(m, q, theta1, theta2, K1, K2);
    return K1 + K2;
  }
  const double d1 = q - theta1, d2 = q - theta2;
  return m.K_cubic_N_m_per_rad3 * (d1 * d1 * d1 + d2 * d2 * d2);  // (3.37): K1 + K2
}

double linkStiffness(const VsaModel& m, double q, double theta1, double theta2) {
  if (m.kind == VsaKind::Awas) {
    const double r = leverArm(m, theta2);
    return 2.0 * m.k_s_N_per_m * r * r * std::cos(2.0 * (q - theta1));  // (3.33)
  }
  if (m.kind == VsaKind::Qbmove)
    return m.sinh_a1_per_rad * m.sinh_k1_Nm * std::cosh(m.sinh_a1_per_rad * (q - theta1)) +
           m.sinh_a2_per_rad * m.sinh_k2_Nm * std::cosh(m.sinh_a2_per_rad * (q - theta2));
  const double d1 = q - theta1, d2 = q - theta2;
  return 3.0 * m.K_cubic_N_m_per_rad3 * (d1 * d1 + d2 * d2);
}

VsaState vsaDynamics(const VsaModel& m, const VsaState& x, double tau1, double tau2, double tau_ext) {
  const double q = x[0], dq = x[1], th1 = x[2], dth1 = x[3], th2 = x[4], dth2 = x[5];
  double sigma_link, load1, load2;  // torque on the link, on motor 1 and on motor 2 (signed as in the equations)
  if (m.kind == VsaKind::Awas) {
    const double r = leverArm(m, th2);
    const double theta_s = q - th1;
    sigma_link = m.k_s_N_per_m * r * r * std::sin(2.0 * theta_s);             // tau_E (3.32)
    load1 = -sigma_link;                                              // B1 th1'' + D1 th1' - tau_E = tau1
    const double s = std::sin(theta_s);
    load2 = -2.0 * m.k_s_N_per_m * m.n_m_per_rad * r * s * s;                           // tau_r (3.35)
  } else {
    double K1, K2;
    if (m.kind == VsaKind::Qbmove) {
      qbmoveSpringTorques(m, q, th1, th2, K1, K2);
    } else {
      const double d1 = q - th1, d2 = q - th2;
      K1 = m.K_cubic_N_m_per_rad3 * d1 * d1 * d1;  // (3.37)
      K2 = m.K_cubic_N_m_per_rad3 * d2 * d2 * d2;
    }
    sigma_link = K1 + K2;
    load1 = -K1;  // (3.36) second line
    load2 = -K2;  // (3.36) third line
  }
  VsaState dx;
  dx[0] = dq;
  dx[1] = (tau_ext - m.N_N_m_s_per_rad * dq - sigma_link) / m.I_kg_m2;     // (3.10)/(3.31)/(3.36) first line
  dx[2] = dth1;
  dx[3] = (tau1 - m.D1_N_m_s_per_rad * dth1 - load1) / m.B1_kg_m2;
  dx[4] = dth2;
  dx[5] = (tau2 - m.D2_N_m_s_per_rad * dth2 - load2) / m.B2_kg_m2;
  return dx;
}

VsaModel readVsaModel(const yaml::Field& f) {
  VsaModel m;
  m.name = f["name"].asString();
  const std::string kind = f["kind"].asString();
  if (kind == "awas") {
    m.kind = VsaKind::Awas;
    m.k_s_N_per_m = f["spring_rate_N_per_m"].asPositive();
    m.r0_m = f["lever_arm_r0_m"].asPositive();
    m.n_m_per_rad = f["ballscrew_ratio_m_per_rad"].asPositive();
    m.r_min_m = f["lever_arm_min_m"].asNonNegative();
    if (m.r_min_m >= m.r0_m) throw InputError(f.path + ".lever_arm_min_m", "must be below lever_arm_r0_m, got " + showValue(m.r_min_m));
  } else if (kind == "agonist_antagonist") {
    m.kind = VsaKind::AgonistAntagonist;
    m.K_cubic_N_m_per_rad3 = f["cubic_spring_Nm_per_rad3"].asPositive();
  } else if (kind == "qbmove") {
    m.kind = VsaKind::Qbmove;
    m.sinh_k1_Nm = f["sinh_k1_Nm"].asPositive();
    m.sinh_a1_per_rad = f["sinh_a1_per_rad"].asPositive();
    m.sinh_k2_Nm = f["sinh_k2_Nm"].asPositive();
    m.sinh_a2_per_rad = f["sinh_a2_per_rad"].asPositive();
    // sinh(a d) overflows a double beyond a d ~ 710: a rate that large is no spring.
    for (const char* key : {"sinh_a1_per_rad", "sinh_a2_per_rad"})
      if (f[key].asDouble() > 100.0) throw InputError(f[key].path, "must be at most 100 1/rad, got " + showValue(f[key].asDouble()));
  } else {
    throw InputError(f.path + ".kind", "expected 'awas', 'agonist_antagonist' or 'qbmove', got " + showValue(kind));
  }
  m.I_kg_m2 = f["link_inertia_kgm2"].asPositive();
  m.N_N_m_s_per_rad = f["link_damping_Nms_per_rad"].asPositive();
  m.B1_kg_m2 = f["motor1_inertia_kgm2"].asPositive();
  m.D1_N_m_s_per_rad = f["motor1_damping_Nms_per_rad"].asPositive();
  m.B2_kg_m2 = f["motor2_inertia_kgm2"].asPositive();
  m.D2_N_m_s_per_rad = f["motor2_damping_Nms_per_rad"].asPositive();
  m.torque_full_scale_Nm = f["torque_full_scale_Nm"].asPositive();
  return m;
}

}  // namespace bioaware::impedance
