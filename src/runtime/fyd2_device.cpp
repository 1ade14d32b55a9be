// The FYD-2 device: the model's controller + safety supervisor on a plant (simulator or board).
#include "bioaware/runtime/fyd2_device.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bioaware::runtime {

using namespace bioaware::softness;

DeviceLimits deviceLimits(const Fyd2Model& m) {
  DeviceLimits l;
  l.reference_depth_m = m.stiffness_eval_min_depth_m;
  const double d = l.reference_depth_m;
  const double lam_lo = m.lambda.at(m.stretch_min_rad), lam_hi = m.lambda.at(m.stretch_max_rad);
  // Constant stiffness sigma = 2 lambda delta (5.1) attainable at the reference depth.
  l.sigma_min_N_per_m = 2.0 * lam_lo * d;
  l.sigma_max_N_per_m = 2.0 * lam_hi * d;
  // F(A) = xi A^2 with A = kappa A_mo(delta) (5.5) and F = lambda delta^2 (5.1):
  // lambda* = xi (kappa A_mo)^2 / delta^2 must lie within the characterization at some depth
  // of a press (1 mm to the finger's maximum, 0.5 mm grid).
  l.xi_min_N_per_m4 = std::numeric_limits<double>::infinity();
  l.xi_max_N_per_m4 = 0.0;
  // With table 5.1's C.F. of theta (areaCorrectionAt) lambda / C.F.^2 is not monotone in theta,
  // so the range is taken over a 1 deg grid of the stretch as well (one value when constant).
  const bool by_theta = m.area_correction_source == AreaCorrectionSource::ByTheta;
  const double step = by_theta ? std::numbers::pi / 180.0 : m.stretch_max_rad - m.stretch_min_rad;
  for (double th = m.stretch_min_rad; th <= m.stretch_max_rad + 1e-9; th += step) {
    const double lam = m.lambda.at(th), cf = areaCorrectionAt(m, th);
    // Constant C.F.: only the two ends of the characterization matter (lambda increases).
    const double lam_min = by_theta ? lam : lam_lo, lam_max = by_theta ? lam : lam_hi;
    for (double dfa = 1e-3; dfa <= m.finger.max_depth_m + 1e-12; dfa += 0.5e-3) {
      const double a = cf * modelContactArea(dfa, m.finger_radius_m, m.half_length_m);
      if (!(a > 0.0)) continue;
      l.xi_min_N_per_m4 = std::min(l.xi_min_N_per_m4, lam_min * dfa * dfa / (a * a));
      l.xi_max_N_per_m4 = std::max(l.xi_max_N_per_m4, lam_max * dfa * dfa / (a * a));
    }
  }
  l.stretch_min_rad = m.stretch_min_rad;
  l.stretch_max_rad = m.stretch_max_rad;
  l.force_max_N = m.finger.max_force_N;
  l.finger_max_depth_m = m.finger.max_depth_m;
  return l;
}

Fyd2Device::Fyd2Device(const Fyd2Model& model, std::unique_ptr<Fyd2Plant> plant, Fyd2ControllerFamily family,
                       DeviceInfo info)
    : model_(model),
      plant_(std::move(plant)),
      family_(family),
      info_(std::move(info)),
      limits_(deviceLimits(model_)),
      safety_(model_),
      controller_(model_) {
  info_.cone_top_radius_m = model_.half_length_m;
  reference_SI_ = model_.sigma_ref_N_per_m;
  manual_rad_ = model_.stretch_min_rad;
  reading_ = plant_->tick();
  request_rad_ = cmd_rad_ = model_.stretch_min_rad;
  configure(ControlMode::Stiffness, reference_SI_);
}

const char* Fyd2Device::refuseMode(ControlMode mode) const {
  if (mode == ControlMode::Fa && !info_.camera)
    return "F(A) tracking needs the camera's contact area: this FYD-2 runs without a camera";
  return nullptr;
}

void Fyd2Device::configure(ControlMode mode, double reference) {
  mode_ = mode;
  if (mode == ControlMode::Manual) {
    manual_rad_ = reference;
    controller_.configure(family_, mode, reference, plant_->dt_s());  // empty: the stretch is held
    ctl_every_ = 1;
    return;
  }
  reference_SI_ = reference;
  ctl_every_ = controllerTicks(model_, family_, mode, plant_->dt_s());
  controller_.configure(family_, mode, reference, ctl_every_ * plant_->dt_s());
}

void Fyd2Device::restart() {
  halted_ = false;
  configure(mode_, mode_ == ControlMode::Manual ? manual_rad_ : reference_SI_);
}

void Fyd2Device::halt() {
  halted_ = true;
  plant_->halt();
}

void Fyd2Device::tick(bool running, double finger_depth_m, DeviceReading& out) {
  const double dt = plant_->dt_s();
  plant_->setFingerDepth(finger_depth_m);
  if (running && !halted_) {
    if (mode_ == ControlMode::Manual) request_rad_ = manual_rad_;
    else if (tick_ % std::uint64_t(ctl_every_) == 0) request_rad_ = controller_.step(reading_);
  } else {
    request_rad_ = model_.stretch_min_rad;  // idle or fault: relax the fabric
  }
  cmd_rad_ = safety_.filter(request_rad_, reading_, dt);
  if (!halted_) plant_->commandStretch(cmd_rad_);
  reading_ = plant_->tick();
  ++tick_;
  Fyd2Truth tr;
  plant_->truth(tr);
  out.t_s = reading_.t_s;
  out.force_N = reading_.force_N;
  out.area_m2 = reading_.area_m2;
  out.frame = reading_.frame_ready;
  out.frame_capture_t_s = reading_.frame_capture_t_s;
  out.depth_true_m = tr.depth_m;
  // (5.3), shown only in contact: sqrt(F / lambda) of load-cell noise would read 0-2.5 mm at rest.
  out.depth_est_m = reading_.force_N >= model_.contact_force_N
                        ? indentationFromForce(reading_.force_N, model_.lambda.at(reading_.stretch_measured_rad))
                        : 0.0;
  out.force_true_N = tr.force_N;
  out.stretch_cmd_rad = cmd_rad_;
  out.stretch_measured_rad = reading_.stretch_measured_rad;
  out.theta1_rad = tr.theta1_rad;
  out.theta2_rad = tr.theta2_rad;
  out.stiffness_true_N_per_m = tr.depth_m > 0.0 ? tr.stiffness_N_per_m() : (std::isnan(tr.depth_m) ? tr.depth_m : 0.0);
  out.crown_m = out.crown_ref_m = std::numeric_limits<double>::quiet_NaN();  // the FYD's, not the FYD-2's
}

int Fyd2Device::safety() const {
  if (const int link = plant_->linkFault()) return kLinkFault + link;
  return int(safety_.status());
}

void Fyd2Device::resetSafety() {
  safety_.reset();
  plant_->resetLinkFault();
}

const char* Fyd2Device::safetyName(int code) const {
  if (code >= kLinkFault) return boardFaultName(devices::BoardStatus(code - kLinkFault));
  return softness::toString(SafetyStatus(code));
}

std::unique_ptr<Fyd2Device> simulatedFyd2Device(const Fyd2Model& model, Fyd2ControllerFamily family, std::uint64_t seed,
                                                bool render_frames) {
  DeviceInfo info;
  info.name = "FYD-2";
  info.kind = "fyd2";
  info.simulated = true;
  info.controller = describeController(model, family, 1.0 / model.board_rate_hz);
  return std::make_unique<Fyd2Device>(model, std::make_unique<SimulatedFyd2Plant>(model, seed, render_frames), family,
                                      std::move(info));
}

std::unique_ptr<Fyd2Device> boardFyd2Device(const Fyd2Model& model, devices::Fyd2Board& board,
                                            Fyd2ControllerFamily family, double rate_hz,
                                            std::array<double, 2> motor_zero_rad, std::string link) {
  DeviceInfo info;
  info.name = "FYD-2";
  info.kind = "fyd2";
  info.simulated = false;
  info.controller = describeController(model, family, 1.0 / rate_hz);
  info.link = std::move(link);
  info.finger = false;  // the subject presses
  info.camera = false;  // no camera is read: no contact area, no F(A) tracking
  return std::make_unique<Fyd2Device>(model, std::make_unique<BoardFyd2Plant>(board, rate_hz, motor_zero_rad), family,
                                      std::move(info));
}

}  // namespace bioaware::runtime
