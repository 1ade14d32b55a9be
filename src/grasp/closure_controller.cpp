// The SoftHand closure controller (ch. 2.3): PID, DC gear motor, encoder, tendon load.
#include "bioaware/grasp/closure_controller.hpp"

#include <algorithm>
#include <cmath>

namespace bioaware::grasp {

const char* toString(PidStatus status) {
  switch (status) {
    case PidStatus::Ok: return "ok";
    case PidStatus::Saturated: return "saturated";
    case PidStatus::BadInput: return "bad_input";
  }
  return "?";
}

PidStatus pidStep(const PidGains& g, PidState& s, double setpoint, double y, double& u) {
  if (!std::isfinite(setpoint) || !std::isfinite(y)) {
    u = 0;
    return PidStatus::BadInput;
  }
  const double dt = g.period_s;
  const double e = setpoint - y;
  const double dy = s.started ? (y - s.last_measurement_rad) / dt : 0.0;
  s.last_measurement_rad = y;
  s.started = true;
  const double trial = g.kp_V_per_rad * e + g.ki_V_per_rad_s * (s.integral_rad_s + e * dt) - g.kd_V_s_per_rad * dy;
  const bool high = trial > g.u_max_V, low = trial < -g.u_max_V;
  // Conditional integration: hold ∫e while saturated in the direction the error pushes.
  if (!(high && e > 0) && !(low && e < 0)) s.integral_rad_s += e * dt;
  u = std::clamp(g.kp_V_per_rad * e + g.ki_V_per_rad_s * s.integral_rad_s - g.kd_V_s_per_rad * dy, -g.u_max_V, g.u_max_V);
  return (high || low) ? PidStatus::Saturated : PidStatus::Ok;
}

double motorTorque(const GearMotorModel& m, double V, double omega) {
  // The driver limits the winding current (the SoftHand's board has a current limit).
  const double i = std::clamp((V - m.torque_constant_Nm_per_A * omega) / m.resistance_ohm, -m.current_limit_A, m.current_limit_A);
  return m.torque_constant_Nm_per_A * i;
}

void motorStep(const GearMotorModel& m, MotorState& s, double V, double load_output_Nm, double dt) {
  const double load = load_output_Nm / (m.gear_ratio * m.gear_efficiency);
  const double accel = (motorTorque(m, V, s.omega_rad_per_s) - m.viscous_friction_Nm_s_per_rad * s.omega_rad_per_s - load) /
                       m.rotor_inertia_kg_m2;
  s.omega_rad_per_s += accel * dt;  // semi-implicit: the new speed moves the angle
  s.theta_rad += s.omega_rad_per_s * dt;
}

long encoderCount(const GearMotorModel& m, double theta) {
  return static_cast<long>(std::floor(theta / (2 * M_PI) * m.encoder_counts_per_rev));
}

double countAngle(const GearMotorModel& m) { return 2 * M_PI / m.encoder_counts_per_rev; }

TendonLoad TendonLoad::freeHand(const SoftHandModel& model) {
  TendonLoad l;
  l.points = 2;
  l.z_m[0] = 0;
  l.T_N[0] = 0;
  l.z_m[1] = model.full_closure_tendon_m;
  l.T_N[1] = model.full_closure_tension_N;
  return l;
}

double TendonLoad::tension(double z) const {
  if (z <= 0 || points < 2) return 0;
  int k = 1;
  while (k < points - 1 && z > z_m[static_cast<std::size_t>(k)]) ++k;
  const auto a = static_cast<std::size_t>(k - 1), b = static_cast<std::size_t>(k);
  if (!(z_m[b] - z_m[a] > 1e-15)) return T_N[b];
  return std::max(0.0, T_N[a] + (T_N[b] - T_N[a]) * (z - z_m[a]) / (z_m[b] - z_m[a]));
}

PidStatus closureStep(const SoftHandModel& model, const TendonLoad& load, ClosureLoop& loop, double closure) {
  const GearMotorModel& m = model.motor;
  const double p = std::isfinite(closure) ? std::clamp(closure, 0.0, 100.0) : closure;
  const double setpoint = outputAngleFromClosure(model, p) * m.gear_ratio;  // motor-shaft rad
  const double measured = static_cast<double>(encoderCount(m, loop.motor.theta_rad)) * countAngle(m);
  loop.status = pidStep(model.pid, loop.pid, setpoint, measured, loop.voltage_V);
  const double dt = model.pid.period_s / loop.substeps;
  for (int k = 0; k < loop.substeps; ++k) {
    const double z = loop.motor.theta_rad / m.gear_ratio * model.spool_radius_m;
    loop.tension_N = load.tension(z);
    motorStep(m, loop.motor, loop.voltage_V, loop.tension_N * model.spool_radius_m, dt);
  }
  return loop.status;
}

double loopClosure(const SoftHandModel& model, const ClosureLoop& loop) {
  return closureFromOutputAngle(model, loop.motor.theta_rad / model.motor.gear_ratio);
}

}  // namespace bioaware::grasp
