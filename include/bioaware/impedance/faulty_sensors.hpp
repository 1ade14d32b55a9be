// The VSA's sensors behind a fault plan: applies a FaultPlan to impedance samples (channels
// named as the log columns: q_rad, theta1_rad, ..., tau_ext_Nm) for the fault-injection tests.
#pragma once

#include <vector>

#include "bioaware/core/fault_plan.hpp"
#include "bioaware/impedance/impedance_log.hpp"

namespace bioaware::impedance {

/// The channel names a plan may use: the log columns without t_s.
const std::vector<std::string>& impedanceSensorChannels();

/// Wraps a FaultInjector; apply() allocates nothing and never throws.
class FaultySensors {
 public:
  /// Throws InputError for a channel that is not an impedance sensor.
  FaultySensors(const FaultPlan& plan, double sample_time_s);
  /// Applies the plan at the sample's true time; false when the sample is not delivered.
  FaultEffect apply(ImpedanceSample& sample) noexcept;

 private:
  FaultInjector injector_;
};

/// A log as a faulty device delivers it: the delivered samples and, for each, the index of
/// the true sample it came from.
struct FaultyLog {
  std::vector<ImpedanceSample> samples;
  std::vector<long> true_index;
};
FaultyLog applyFaults(const std::vector<ImpedanceSample>& log, const FaultPlan& plan, double sample_time_s);

}  // namespace bioaware::impedance
