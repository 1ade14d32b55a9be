// The FYD-2 device: controller + safety supervisor on a plant (simulator or motor board).
#include "bioaware/server/fyd2_device.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bioaware::server {

using namespace bioaware::softness;

DeviceLimits deviceLimits(const Fyd2Model& m) {
  DeviceLimits l;
  l.reference_depth = m.stiffness_eval_min_depth;
  const double d = l.reference_depth;
  const double lam_lo = m.lambda.at(m.stretch_min), lam_hi = m.lambda.at(m.stretch_max);
  // Constant stiffness sigma = 2 lambda delta (5.1) attainable at the reference depth.
  l.sigma_min = 2.0 * lam_lo * d;
  l.sigma_max = 2.0 * lam_hi * d;
  // F(A) = xi A^2 with A = kappa A_mo(delta) (5.5) and F = lambda delta^2 (5.1):
  // lambda* = xi (kappa A_mo)^2 / delta^2 must lie within the characterization at some depth
  // of a press (1 mm to the finger's maximum, 0.5 mm grid).
  l.xi_min = std::numeric_limits<double>::infinity();
  l.xi_max = 0.0;
  for (double dfa = 1e-3; dfa <= m.finger_max_depth + 1e-12; dfa += 0.5e-3) {
    const double a = m.area_correction * modelContactArea(dfa, m.finger_radius, m.half_length);
    if (!(a > 0.0)) continue;
    l.xi_min = std::min(l.xi_min, lam_lo * dfa * dfa / (a * a));
    l.xi_max = std::max(l.xi_max, lam_hi * dfa * dfa / (a * a));
  }
  l.stretch_min = m.stretch_min;
  l.stretch_max = m.stretch_max;
  l.force_max = m.finger_max_force;
  l.finger_max_depth = m.finger_max_depth;
  return l;
}

// ---------------------------------------------------------------- the motor board as a plant
BoardFyd2Plant::BoardFyd2Plant(devices::Fyd2Board& board, double rate_hz, std::array<double, 2> zero_rad)
    : board_(board), dt_(1.0 / rate_hz), zero_(zero_rad) {
  reading_.stretch_measured = std::numeric_limits<double>::quiet_NaN();
}

void BoardFyd2Plant::fail(devices::BoardStatus s) {
  if (fault_ != devices::BoardStatus::Ok) return;
  fault_ = s;
  board_.stop();  // motors off; bounded by the link's timeout, its status changes nothing
}

void BoardFyd2Plant::commandStretch(double th) {
  if (fault_ != devices::BoardStatus::Ok) return;
  const devices::BoardStatus s = board_.setMotorPositions({zero_[0] + th, zero_[1] - th});
  if (s != devices::BoardStatus::Ok) fail(s);
}

const Fyd2Reading& BoardFyd2Plant::tick() {
  ++ticks_;
  reading_.t = double(ticks_) * dt_;
  reading_.force_fresh = false;
  reading_.frame_ready = false;
  if (fault_ != devices::BoardStatus::Ok) return reading_;
  devices::EncoderReading enc;
  devices::BoardStatus s = board_.readEncoders(enc);
  if (s != devices::BoardStatus::Ok) {
    fail(s);
    return reading_;
  }
  for (int i = 0; i < 2; ++i) {
    // The AS5045 reads the angle modulo a turn: relative to the zero, in (-pi, pi].
    double a = std::remainder(enc.angle_rad[i] - zero_[i], 2.0 * std::numbers::pi);
    angle_[i] = a;
  }
  reading_.stretch_measured = 0.5 * (angle_[0] - angle_[1]);  // theta_s = (theta_1 - theta_2) / 2
  devices::LoadCellReading lc;
  s = board_.readLoadCell(lc);
  if (s != devices::BoardStatus::Ok) {
    fail(s);
    return reading_;
  }
  reading_.force = lc.force_N;
  reading_.overrange = lc.over_range;
  reading_.force_fresh = true;
  return reading_;
}

bool BoardFyd2Plant::truth(Fyd2Truth& out) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out = Fyd2Truth{};
  out.theta1 = angle_[0];  // measured, the only angles there are
  out.theta2 = angle_[1];
  out.depth = out.force = out.area = out.lambda = nan;
  return false;
}

// ---------------------------------------------------------------- the device
Fyd2Device::Fyd2Device(const Fyd2Model& model, std::unique_ptr<Fyd2Plant> plant, bool improved, DeviceInfo info)
    : model_(model),
      plant_(std::move(plant)),
      improved_(improved),
      info_(std::move(info)),
      limits_(deviceLimits(model_)),
      safety_(model_) {
  info_.cone_top_radius = model_.half_length;
  reference_ = model_.sigma_ref;
  manual_ = model_.stretch_min;
  reading_ = plant_->tick();
  request_ = cmd_ = model_.stretch_min;
  configure(ControlMode::stiffness, reference_);
}

const char* Fyd2Device::refuseMode(ControlMode mode) const {
  if (mode == ControlMode::fa && !info_.camera)
    return "F(A) tracking needs the camera's contact area: this FYD-2 runs without a camera";
  return nullptr;
}

void Fyd2Device::configure(ControlMode mode, double reference) {
  // emplace constructs in place: no allocation, so this may run inside the loop.
  const Fyd2Model& m = model_;
  mode_ = mode;
  if (mode == ControlMode::manual) {
    manual_ = reference;
  } else {
    reference_ = reference;
    if (mode == ControlMode::stiffness) {
      if (improved_) improved_stiffness_.emplace(m, reference, m.improved_lead, m.improved_trim_gain);
      else thesis_stiffness_.emplace(m, reference);
    } else {
      if (improved_) improved_fa_.emplace(m, reference, m.improved_lead, m.improved_kappa_gain);
      else thesis_fa_.emplace(m, reference);
    }
  }
  const double period = improved_ ? 1.0 / m.improved_rate : 1.0 / m.thesis_rate;
  ctl_every_ = std::max(1, int(std::lround(period / plant_->dt())));
}

double Fyd2Device::controllerStep(const Fyd2Reading& r) {
  switch (mode_) {
    case ControlMode::stiffness:
      return improved_ ? improved_stiffness_->step(r) : thesis_stiffness_->step(r);
    case ControlMode::fa:
      return improved_ ? improved_fa_->step(r) : thesis_fa_->step(r);
    case ControlMode::manual:
      return manual_;
  }
  return model_.stretch_min;
}

void Fyd2Device::tick(bool running, double finger_depth, DeviceReading& out) {
  const double dt = plant_->dt();
  plant_->setFingerDepth(finger_depth);
  if (running) {
    if (tick_ % std::uint64_t(ctl_every_) == 0 || mode_ == ControlMode::manual) request_ = controllerStep(reading_);
  } else {
    request_ = model_.stretch_min;  // idle or fault: relax the fabric
  }
  cmd_ = safety_.filter(request_, reading_, dt);
  plant_->commandStretch(cmd_);
  reading_ = plant_->tick();
  ++tick_;
  Fyd2Truth tr;
  plant_->truth(tr);
  out.t = reading_.t;
  out.force = reading_.force;
  out.area = reading_.area;
  out.frame = reading_.frame_ready;
  out.frame_capture_t = reading_.frame_capture_t;
  out.depth_true = tr.depth;
  // (5.3), shown only in contact: sqrt(F / lambda) of load-cell noise would read 0-2.5 mm at rest.
  out.depth_est = reading_.force >= model_.contact_force
                      ? indentationFromForce(reading_.force, model_.lambda.at(reading_.stretch_measured))
                      : 0.0;
  out.stretch_cmd = cmd_;
  out.stretch_measured = reading_.stretch_measured;
  out.theta1 = tr.theta1;
  out.theta2 = tr.theta2;
  out.stiffness_true = tr.depth > 0.0 ? tr.stiffness() : (std::isnan(tr.depth) ? tr.depth : 0.0);
  out.crown = out.crown_ref = std::numeric_limits<double>::quiet_NaN();  // the FYD's, not the FYD-2's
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
  if (code >= kLinkFault) {
    switch (devices::BoardStatus(code - kLinkFault)) {
      case devices::BoardStatus::Ok: return "ok";
      case devices::BoardStatus::Timeout: return "board_timeout";
      case devices::BoardStatus::BadChecksum: return "board_bad_checksum";
      case devices::BoardStatus::Nack: return "board_nack";
      case devices::BoardStatus::ProtocolError: return "board_protocol_error";
      case devices::BoardStatus::InvalidArgument: return "board_invalid_argument";
      case devices::BoardStatus::Disconnected: return "board_disconnected";
      case devices::BoardStatus::IoError: return "board_io_error";
    }
    return "board_fault";
  }
  return softness::toString(SafetyStatus(code));
}

}  // namespace bioaware::server
