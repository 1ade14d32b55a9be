// FYD-2 tracking sessions: finger profile, control at its rate, safety, metrics.
#include "bioaware/softness/fyd2_session.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"

namespace bioaware::softness {
namespace {

/// The subject's finger: presses at `speed` until the load cell reads `max_force` (or the
/// depth limit), holds, releases to 2 mm above the fabric, pauses, again.
class FingerProfile {
 public:
  explicit FingerProfile(const Fyd2Model& m) : m_(m) {}
  double step(double force, double dt) {
    switch (phase_) {
      case Phase::press:
        depth_ += m_.finger_speed * dt;
        if (force >= m_.finger_max_force || depth_ >= m_.finger_max_depth) phase_ = Phase::hold, timer_ = 0.0;
        break;
      case Phase::hold:
        if ((timer_ += dt) >= m_.hold) phase_ = Phase::release;
        break;
      case Phase::release:
        depth_ -= m_.finger_speed * dt;
        if (depth_ <= -2e-3) phase_ = Phase::pause, timer_ = 0.0;
        break;
      case Phase::pause:
        if ((timer_ += dt) >= m_.pause) phase_ = Phase::press, ++presses_;
        break;
    }
    return depth_;
  }
  int presses() const { return presses_; }

 private:
  enum class Phase { press, hold, release, pause };
  const Fyd2Model& m_;
  Phase phase_ = Phase::pause;
  double depth_ = -2e-3, timer_ = 0.0;
  int presses_ = 0;
};

}  // namespace

SessionResult runSession(const Fyd2Model& model, const SessionOptions& o) {
  if (!(o.duration_s > 0.0)) throw InputError("duration_s", "must be > 0, got " + showValue(o.duration_s));
  if (!(o.reference >= 0.0)) throw InputError("reference", "must be > 0, got " + showValue(o.reference));
  if (o.log_every < 1) throw InputError("log_every", "must be >= 1, got " + showValue(o.log_every));
  const bool stiff = o.mode == TrackingMode::stiffness;
  const double ref = o.reference > 0.0 ? o.reference : (stiff ? model.sigma_ref : model.xi_specimen1);
  std::unique_ptr<Fyd2Controller> ctl;
  if (stiff) {
    ctl = o.improved ? std::unique_ptr<Fyd2Controller>(new ImprovedStiffnessController(model, ref, model.improved_lead, model.improved_trim_gain))
                     : std::unique_ptr<Fyd2Controller>(new ThesisStiffnessController(model, ref));
  } else {
    ctl = o.improved ? std::unique_ptr<Fyd2Controller>(new ImprovedFaController(model, ref, model.improved_lead, model.improved_kappa_gain))
                     : std::unique_ptr<Fyd2Controller>(new ThesisFaController(model, ref));
  }
  // The stiffness loops do not use the camera: render frames only for F(A).
  Fyd2Simulator sim(model, o.seed, o.render_frames && !stiff);
  SafetySupervisor safety(model);
  FingerProfile finger(model);
  const double dt = sim.dt();
  const int ctl_every = std::max(1, int(std::lround(ctl->period() / dt)));
  const long n = long(std::ceil(o.duration_s / dt));
  SessionResult res;
  // Force history for pairing each frame with the force at its exposure (1 entry per tick).
  std::vector<double> force_hist(std::size_t(n) + 1, 0.0);
  Fyd2Reading r = sim.tick();
  double request = r.stretch_measured, cmd = request;
  double se = 0.0, se_area = 0.0, max_ref_area = 0.0;
  int within = 0;
  const long report_every = std::max(1L, n / 100);
  for (long k = 0; k < n; ++k) {
    if (stopRequested()) {
      res.stopped = true;
      break;
    }
    if (o.progress && k % report_every == 0) o.progress(double(k) / double(n));
    sim.setFingerDepth(finger.step(r.force, dt));
    if (k % ctl_every == 0) request = ctl->step(r);
    cmd = safety.filter(request, r, dt);
    sim.commandStretch(cmd);
    r = sim.tick();
    force_hist[std::size_t(k)] = r.force;
    const Fyd2Truth& tr = sim.truth();
    if (stiff && r.t >= model.settle && tr.depth >= model.stiffness_eval_min_depth) {
      const double e = (tr.stiffness() - ref) * 1e-3;
      se += e * e;
      ++res.stiffness_samples;
    }
    if (!stiff && r.frame_ready && r.area > 0.0 && r.t >= model.settle) {
      const long kc = std::clamp(long(std::lround(r.frame_capture_t / dt)) - 1, 0L, k);
      const double f = force_hist[std::size_t(kc)];
      if (f >= model.fa_force_lo && f <= model.fa_force_hi) {
        const double a_ref = std::sqrt(f / ref);
        const double f_ref = ref * r.area * r.area;
        if (std::abs(f - f_ref) <= 0.25 * f_ref) ++within;
        se_area += (r.area - a_ref) * (r.area - a_ref);
        max_ref_area = std::max(max_ref_area, a_ref);
        res.log.pair_area_mm2.push_back(r.area * 1e6);
        res.log.pair_force_N.push_back(f);
        res.log.pair_reference_area_mm2.push_back(a_ref * 1e6);
        res.log.pair_t.push_back(r.frame_capture_t);
      }
    }
    if (k % o.log_every == 0) {
      res.log.t.push_back(r.t);
      res.log.depth_mm.push_back(tr.depth * 1e3);
      res.log.force_N.push_back(tr.force);
      res.log.stretch_deg.push_back(0.5 * (tr.theta1 - tr.theta2) * 180.0 / std::numbers::pi);
      res.log.stiffness_true_N_per_mm.push_back(tr.depth > 0.0 ? tr.stiffness() * 1e-3 : 0.0);
      res.log.stiffness_reference_N_per_mm.push_back(ref * 1e-3);
    }
  }
  res.safety = safety.status();
  res.presses = finger.presses();
  if (res.stiffness_samples > 0) res.stiffness_rmse_N_per_mm = std::sqrt(se / res.stiffness_samples);
  res.fa_pairs = int(res.log.pair_area_mm2.size());
  if (res.fa_pairs > 0) {
    res.within25_fraction = double(within) / res.fa_pairs;
    res.area_rmse_mm2 = std::sqrt(se_area / res.fa_pairs) * 1e6;
    res.area_rmsep = res.area_rmse_mm2 / (max_ref_area * 1e6);
  }
  return res;
}

}  // namespace bioaware::softness
