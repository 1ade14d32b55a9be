// The simulated qb SoftHand: the closure loop of ch. 2.3 on the adaptive synergy's tendon.
#include "bioaware/runtime/softhand_plant.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bioaware::runtime {

SoftHandPlant::SoftHandPlant(const grasp::SoftHandModel& model)
    : model_(model), load_(grasp::TendonLoad::freeHand(model_)) {}

std::string SoftHandPlant::describe() const {
  std::ostringstream s;
  s << "Model: qb SoftHand (PISA/IIT SoftHand, adaptive synergy, " << model_.joints() << " joints, one motor)\r\n"
    << "Sensors: 3 (motor closure 0.." << kSoftHandClosedTicks << " ticks; 2 not fitted: 0)\r\n"
    << "Currents: 2 (motor, mA; 0)\r\n"
    << "Current limit: " << std::lround(model_.motor.current_limit_A * 1e3) << " mA\r\n";
  return s.str();
}

void SoftHandPlant::step(std::uint8_t activation, const std::array<std::int32_t, 2>& ref) {
  if (activation & 1) {
    grasp::closureStep(model_, load_, loop_, ref[0] / kSoftHandClosedTicks * 100.0);
    return;
  }
  // Off: no voltage, the bands open the hand against the motor's friction and back-emf.
  loop_.voltage_V = 0.0;
  loop_.pid = grasp::PidState{};  // the PID starts afresh when switched on
  const double dt = model_.pid.period_s / loop_.substeps;
  for (int k = 0; k < loop_.substeps; ++k) {
    const double z = loop_.motor.theta_rad / model_.motor.gear_ratio * model_.spool_radius_m;
    loop_.tension_N = load_.tension(z);
    grasp::motorStep(model_.motor, loop_.motor, 0.0, loop_.tension_N * model_.spool_radius_m, dt);
  }
}

double SoftHandPlant::closure_percent() const { return grasp::loopClosure(model_, loop_); }

double SoftHandPlant::current_A() const {
  const grasp::GearMotorModel& m = model_.motor;
  return grasp::motorTorque(m, loop_.voltage_V, loop_.motor.omega_rad_per_s) / m.torque_constant_Nm_per_A;
}

std::array<std::int32_t, 2> SoftHandPlant::motorTicks() const {
  return {static_cast<std::int32_t>(std::lround(closure_percent() / 100.0 * kSoftHandClosedTicks)), 0};
}

void SoftHandPlant::measurements(std::int16_t* ticks) const {
  ticks[0] = static_cast<std::int16_t>(std::clamp(motorTicks()[0], -32768, 32767));
  ticks[1] = 0;
  ticks[2] = 0;
}

std::array<std::int16_t, 2> SoftHandPlant::currents_mA() const {
  return {static_cast<std::int16_t>(std::lround(current_A() * 1e3)), 0};
}

std::array<std::int32_t, 2> SoftHandPlant::referenceLimits() const {
  // Closure beyond 100 % is held there by the loop; the firmware passes up to its own limit.
  return {static_cast<std::int32_t>(kSoftHandClosedTicks), 0};
}

}  // namespace bioaware::runtime
