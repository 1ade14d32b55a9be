// A fault plan applied to the VSA's sensor samples.
#include "bioaware/impedance/faulty_sensors.hpp"

namespace bioaware::impedance {

const std::vector<std::string>& impedanceSensorChannels() {
  static const std::vector<std::string> c = {"q_rad",   "theta1_rad",    "theta2_rad", "tau1_Nm",
                                             "tau2_Nm", "tau_spring_Nm", "tau_ext_Nm"};
  return c;
}

FaultySensors::FaultySensors(const FaultPlan& plan, double T) : injector_(plan, impedanceSensorChannels(), T) {}

FaultEffect FaultySensors::apply(ImpedanceSample& s) noexcept {
  double v[7] = {s.q_rad, s.theta1_rad, s.theta2_rad, s.tau1_Nm, s.tau2_Nm, s.tau_spring_Nm, s.tau_ext_Nm};
  const FaultEffect e = injector_.apply(s.t_s, v);
  s = {e.t_s, v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
  return e;
}

FaultyLog applyFaults(const std::vector<ImpedanceSample>& log, const FaultPlan& plan, double T) {
  FaultySensors sensors(plan, T);
  FaultyLog out;
  out.samples.reserve(log.size());
  out.true_index.reserve(log.size());
  for (std::size_t k = 0; k < log.size(); ++k) {
    ImpedanceSample s = log[k];
    if (!sensors.apply(s).deliver) continue;
    out.samples.push_back(s);
    out.true_index.push_back(static_cast<long>(k));
  }
  return out;
}

}  // namespace bioaware::impedance
