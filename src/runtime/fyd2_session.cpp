// FYD-2 tracking sessions: the finger-press profile and the device's tick, and the metrics.
#include "bioaware/runtime/fyd2_session.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/runtime/fa_pairing.hpp"
#include "bioaware/runtime/finger_press.hpp"
#include "bioaware/runtime/fyd2_device.hpp"

namespace bioaware::runtime {

using namespace bioaware::softness;

SessionResult runSession(const Fyd2Model& model, const SessionOptions& o) {
  if (!(o.duration_s > 0.0)) throw InputError("duration_s", "must be > 0, got " + showValue(o.duration_s));
  if (!(o.reference_SI >= 0.0)) throw InputError("reference", "must be > 0, got " + showValue(o.reference_SI));
  if (o.log_every < 1) throw InputError("log_every", "must be >= 1, got " + showValue(o.log_every));
  if (o.mode == ControlMode::Manual) throw InputError("mode", "a tracking session is stiffness or fa, got 'manual'");
  const bool stiff = o.mode == ControlMode::Stiffness;
  const double ref = o.reference_SI > 0.0 ? o.reference_SI : (stiff ? model.sigma_ref_N_per_m : model.xi_specimen1_N_per_m4);
  // The stiffness loops do not use the camera: render frames only for F(A).
  const auto device = simulatedFyd2Device(model, o.controller, o.seed, o.render_frames && !stiff);
  device->configure(o.mode, ref);
  FingerPress finger(model.finger);
  // The subject presses to the top of fig. 5.8 over and over, the first press after a pause.
  finger.press(model.finger.max_force_N, FingerPress::kForever, model.finger.pause_s);
  const double dt = device->dt_s();
  FaPairing pairing(dt, model.fa_force_lo_N, model.fa_force_hi_N);
  const long n = long(std::ceil(o.duration_s / dt));
  SessionResult res;
  DeviceReading r;
  double se = 0.0, se_area = 0.0, max_ref_area = 0.0;
  int within = 0;
  for (long k = 0; k < n; ++k) {
    if (stopRequested()) {
      res.stopped = true;
      device->halt();
      break;
    }
    device->tick(true, finger.step(r.force_N, dt), r);
    if (stiff && r.t_s >= model.settle_s && r.depth_true_m >= model.stiffness_eval_min_depth_m) {
      const double e = (r.stiffness_true_N_per_m - ref) * 1e-3;
      se += e * e;
      ++res.stiffness_samples;
    }
    double area = 0.0, force = 0.0;
    const bool paired = !stiff && pairing.update(r, area, force);  // records every tick's force
    if (paired && r.t_s >= model.settle_s) {
      const double a_ref = std::sqrt(force / ref);
      const double f_ref = ref * area * area;
      if (std::abs(force - f_ref) <= 0.25 * f_ref) ++within;
      se_area += (area - a_ref) * (area - a_ref);
      max_ref_area = std::max(max_ref_area, a_ref);
      res.log.pair_area_mm2.push_back(area * 1e6);
      res.log.pair_force_N.push_back(force);
      res.log.pair_reference_area_mm2.push_back(a_ref * 1e6);
      res.log.pair_t_s.push_back(r.frame_capture_t_s);
    }
    if (k % o.log_every == 0) {
      res.log.t_s.push_back(r.t_s);
      res.log.depth_mm.push_back(r.depth_true_m * 1e3);
      res.log.force_N.push_back(r.force_true_N);
      res.log.stretch_deg.push_back(0.5 * (r.theta1_rad - r.theta2_rad) * 180.0 / std::numbers::pi);
      res.log.stiffness_true_N_per_mm.push_back(r.stiffness_true_N_per_m * 1e-3);
      res.log.stiffness_reference_N_per_mm.push_back(ref * 1e-3);
    }
  }
  res.safety = SafetyStatus(device->safety());
  res.presses = finger.started();
  if (res.stiffness_samples > 0) res.stiffness_rmse_N_per_mm = std::sqrt(se / res.stiffness_samples);
  res.fa_pairs = int(res.log.pair_area_mm2.size());
  if (res.fa_pairs > 0) {
    res.within25_fraction = double(within) / res.fa_pairs;
    res.area_rmse_mm2 = std::sqrt(se_area / res.fa_pairs) * 1e6;
    res.area_rmsep = res.area_rmse_mm2 / (max_ref_area * 1e6);
  }
  return res;
}

}  // namespace bioaware::runtime
