// Private to the runtime (not installed): an observer's estimate and the sample it was fed as
// the ImpedancePoint a VSA source streams (its truth is the source's to add).
#pragma once

#include <limits>

#include "bioaware/impedance/impedance_log.hpp"
#include "bioaware/impedance/impedance_observer.hpp"
#include "bioaware/runtime/vsa_replay.hpp"

namespace bioaware::runtime {

/// The point of estimate `e` after sample `fed`, both times shifted by `t_offset_s`; the
/// truth NaN (a real device's; a simulation sets its own).
inline ImpedancePoint impedancePoint(const impedance::ImpedanceEstimate& e, const impedance::ImpedanceSample& fed,
                                     double t_offset_s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ImpedancePoint p;
  p.t_s = t_offset_s + e.t_s;
  p.stiffness_est_Nm_per_rad = e.stiffness_Nm_per_rad;
  p.damping_est_Nms_per_rad = e.damping_Nms_per_rad;
  p.inertia_est_kgm2 = e.inertia_kgm2;
  p.stiffness_true_Nm_per_rad = p.damping_true_Nms_per_rad = p.inertia_true_kgm2 = nan;
  p.sample_t_s = t_offset_s + fed.t_s;
  p.q_rad = fed.q_rad;
  p.theta1_rad = fed.theta1_rad;
  p.theta2_rad = fed.theta2_rad;
  p.tau_spring_Nm = fed.tau_spring_Nm;
  p.tau1_Nm = fed.tau1_Nm;
  p.tau2_Nm = fed.tau2_Nm;
  return p;
}

}  // namespace bioaware::runtime
