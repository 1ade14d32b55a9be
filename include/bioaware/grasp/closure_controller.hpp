// The SoftHand closure controller of ch. 2.3: closure 0–100 % → motor position, a discrete
// PID with anti-windup on a simulated DC motor through the 516:1 gearbox and its encoder.
#pragma once

#include <array>

#include "bioaware/grasp/softhand.hpp"

namespace bioaware::grasp {

enum class PidStatus {
  Ok,
  Saturated,  ///< the output is at ±u_max_V; the integrator is held (anti-windup)
  BadInput,   ///< a non-finite setpoint or measurement: output 0, state untouched
};
const char* toString(PidStatus status);

struct PidState {
  double integral_rad_s = 0;        ///< ∫e dt
  double last_measurement_rad = 0;  ///< for the derivative on the measurement
  bool started = false;
};

/// One PID period: u = kp e + ki ∫e + kd d(−y)/dt, e = setpoint − y, clamped to ±u_max_V.
/// Anti-windup by conditional integration: the integral grows only when the output is not
/// saturated or the error drives it back. Allocates nothing, never throws.
PidStatus pidStep(const PidGains& gains, PidState& state, double setpoint, double measurement, double& output);

/// The motor shaft (inductance neglected: L/R ≪ the mechanical time constant).
struct MotorState {
  double theta_rad = 0;      ///< motor-shaft angle
  double omega_rad_per_s = 0;
};
/// Motor-shaft torque (N·m) of voltage V at speed ω: kt (V − kt ω) / R.
double motorTorque(const GearMotorModel& motor, double voltage_V, double omega_rad_per_s);
/// One semi-implicit Euler step: J ω̇ = kt i − b ω − τ_load,out / (N η).
void motorStep(const GearMotorModel& motor, MotorState& state, double voltage_V, double load_output_Nm, double dt_s);
/// Encoder count of a motor-shaft angle (floor of θ · counts / 2π).
long encoderCount(const GearMotorModel& motor, double theta_rad);
/// Motor-shaft angle of one count (rad).
double countAngle(const GearMotorModel& motor);

/// Tendon tension as a function of tendon travel z: piecewise linear through up to
/// kMaxPoints (z, T) points, zero for z ≤ 0 (a slack tendon), extrapolated past the last.
struct TendonLoad {
  static constexpr int kMaxPoints = 64;
  std::array<double, kMaxPoints> z_m{}, T_N{};
  int points = 0;
  /// The free hand: T = z / (R Ka⁻¹ Rᵀ) (linear; joint limits are not modelled).
  static TendonLoad freeHand(const SoftHandModel& model);
  double tension(double z_m) const;  ///< allocation-free
};

/// The closed loop: PID on the encoder, motor, gearbox, spool, tendon load.
struct ClosureLoop {
  MotorState motor;
  PidState pid;
  double voltage_V = 0;
  double tension_N = 0;
  PidStatus status = PidStatus::Ok;
  int substeps = 10;  ///< motor integration steps per control period
};

/// One control period towards `closure_percent` (clamped to 0–100): reads the encoder,
/// runs the PID, integrates the motor under the tendon load. Allocates nothing, never throws.
PidStatus closureStep(const SoftHandModel& model, const TendonLoad& load, ClosureLoop& loop, double closure_percent);
/// Closure (%) of the loop's current motor position.
double loopClosure(const SoftHandModel& model, const ClosureLoop& loop);

}  // namespace bioaware::grasp
