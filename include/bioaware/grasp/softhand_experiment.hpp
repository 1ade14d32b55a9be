// The SoftHand experiment of ch. 2.3 end to end: the closure controller drives the tendon to a
// commanded closure against an object; the settled tension gives the quasi-static grasp.
#pragma once

#include <vector>

#include "bioaware/core/json.hpp"
#include "bioaware/grasp/softhand_grasp.hpp"

namespace bioaware::grasp {

struct SoftHandTrial {
  double closure_percent = 0;       ///< commanded
  double settled_tension_N = 0;     ///< tendon tension when the loop has settled
  double settled_closure_percent = 0;
  bool motor_stalled = false;       ///< the PID ended saturated (tension at the motor's limit)
  double stall_tension_N = 0;       ///< the motor's limit: stall torque / spool radius
  SoftHandGraspResult grasp;        ///< at the settled tension
  std::vector<double> t_s, closure, tension_N;  ///< step response from the open hand, every `sample_s`
};

/// Runs the closure loop for `duration_s` from the open hand towards `closure_percent` on the
/// object's tendon load (graspTendonLoad at the stall tension), then graspObject at the tension
/// it settled at. InputError for a closure outside 0–100 or a non-positive duration.
SoftHandTrial runSoftHandTrial(const SoftHandModel& model, const CylinderObject& object, double closure_percent,
                               double duration_s = 20.0, double sample_s = 0.02);

/// The grasp as JSON (units in the names).
Json softHandGraspJson(const SoftHandModel& model, const SoftHandGraspResult& grasp);
Json softHandTrialJson(const SoftHandModel& model, const SoftHandTrial& trial);

}  // namespace bioaware::grasp
