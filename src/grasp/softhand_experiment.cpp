// The SoftHand closure experiment (ch. 2.3): closure loop on the grasp's tendon load, then the grasp.
#include "bioaware/grasp/softhand_experiment.hpp"

#include <cmath>

#include "bioaware/core/error.hpp"

namespace bioaware::grasp {

SoftHandTrial runSoftHandTrial(const SoftHandModel& m, const CylinderObject& o, double closure, double duration, double sample) {
  if (!(closure >= 0 && closure <= 100)) throw InputError("closure_percent", "must be in 0..100, got " + showValue(closure));
  if (!(duration > 0) || !std::isfinite(duration)) throw InputError("duration_s", "must be positive, got " + showValue(duration));
  SoftHandTrial t;
  t.closure_percent = closure;
  t.stall_tension_N = m.motor.stallOutputTorque() / m.spool_radius_m;
  const TendonLoad load = graspTendonLoad(m, o, t.stall_tension_N);
  ClosureLoop loop;
  const int steps = static_cast<int>(std::ceil(duration / m.pid.period_s));
  const int every = std::max(1, static_cast<int>(std::lround(sample / m.pid.period_s)));
  for (int k = 0; k < steps; ++k) {
    closureStep(m, load, loop, closure);
    if (k % every == 0) {
      t.t_s.push_back((k + 1) * m.pid.period_s);
      t.closure.push_back(loopClosure(m, loop));
      t.tension_N.push_back(loop.tension_N);
    }
  }
  t.settled_tension_N = loop.tension_N;
  t.settled_closure_percent = loopClosure(m, loop);
  t.motor_stalled = loop.status == PidStatus::Saturated;
  t.grasp = graspObject(m, o, std::max(t.settled_tension_N, 1e-9));
  return t;
}

Json softHandGraspJson(const SoftHandModel& m, const SoftHandGraspResult& g) {
  Json contacts = Json::array();
  for (std::size_t i = 0; i < g.contacts.size(); ++i) {
    const SoftHandContact& c = g.contacts[i];
    contacts.push_back({{"finger", c.finger < 0 ? std::string("palm") : m.hand.fingers[static_cast<std::size_t>(c.finger)].name},
                        {"link", c.link},
                        {"point_m", toJson(c.point)},
                        {"normal", toJson(c.normal)},
                        {"tension_at_contact_N", c.tension_N},
                        {"force_N", toJson(g.f.segment<3>(3 * static_cast<Eigen::Index>(i)))},
                        {"normal_force_N", g.normal_force[static_cast<Eigen::Index>(i)]}});
  }
  return {{"status", toString(g.status)},
          {"tension_N", g.tension_N},
          {"contacts", contacts},
          {"total_normal_force_N", g.total_normal_force_N},
          {"squeeze_N", g.squeeze_N},
          {"holding_torque_friction_Nm", g.holding_torque_friction_Nm},
          {"holding_torque_first_slip_Nm", g.holding_torque_first_slip_Nm},
          {"contacts_outside_friction_cone", g.contacts_outside_cone},
          {"opening_contacts", g.opening_contacts},
          {"joints_at_limit", g.joints_at_limit},
          {"closure_percent_at_last_contact", g.closure_percent_at_contact},
          {"tendon_travel_m", g.tendon_travel_m},
          {"tendon_stiffness_N_per_m", g.tendon_stiffness_N_per_m},
          {"force_balance_residual_N", g.force_balance_residual_N},
          {"joint_balance_residual_Nm", g.joint_balance_residual_Nm},
          {"q_contact_rad", toJson(g.q_contact)},
          {"dq_rad", toJson(g.dq)}};
}

Json softHandTrialJson(const SoftHandModel& m, const SoftHandTrial& t) {
  return {{"closure_percent", t.closure_percent},
          {"contacts", t.grasp.contacts.size()},  // 0: the hand closed without reaching the object
          {"total_normal_force_N", t.grasp.total_normal_force_N},
          {"settled_closure_percent", t.settled_closure_percent},
          {"settled_tension_N", t.settled_tension_N},
          {"stall_tension_N", t.stall_tension_N},
          {"motor_stalled", t.motor_stalled},
          {"grasp", softHandGraspJson(m, t.grasp)}};
}

}  // namespace bioaware::grasp
