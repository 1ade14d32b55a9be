// The FYD-2 motor board as a plant: three transactions a tick, the first failure latched.
#include "bioaware/runtime/fyd2_plant.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace bioaware::runtime {

using softness::Fyd2Reading;
using softness::Fyd2Truth;

BoardFyd2Plant::BoardFyd2Plant(devices::Fyd2Board& board, double rate_hz, std::array<double, 2> zero_rad)
    : board_(board), dt_s_(1.0 / rate_hz), zero_rad_(zero_rad) {
  reading_.stretch_measured_rad = std::numeric_limits<double>::quiet_NaN();
}

void BoardFyd2Plant::fail(devices::BoardStatus s) {
  if (fault_ != devices::BoardStatus::Ok) return;
  fault_ = s;
  board_.stop();  // motors off; bounded by the link's timeout, its status changes nothing
}

void BoardFyd2Plant::commandStretch(double th) {
  if (fault_ != devices::BoardStatus::Ok) return;
  const devices::BoardStatus s = board_.setMotorPositions({zero_rad_[0] + th, zero_rad_[1] - th});
  if (s != devices::BoardStatus::Ok) fail(s);
}

const Fyd2Reading& BoardFyd2Plant::tick() {
  ++ticks_;
  reading_.t_s = double(ticks_) * dt_s_;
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
    angle_rad_[i] = std::remainder(enc.angle_rad[i] - zero_rad_[i], 2.0 * std::numbers::pi);
  }
  reading_.stretch_measured_rad = 0.5 * (angle_rad_[0] - angle_rad_[1]);  // theta_s = (theta_1 - theta_2) / 2
  devices::LoadCellReading lc;
  s = board_.readLoadCell(lc);
  if (s != devices::BoardStatus::Ok) {
    fail(s);
    return reading_;
  }
  reading_.force_N = lc.force_N;
  reading_.overrange = lc.over_range;
  reading_.force_fresh = true;
  return reading_;
}

bool BoardFyd2Plant::truth(Fyd2Truth& out) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out = Fyd2Truth{};
  out.theta1_rad = angle_rad_[0];  // measured, the only angles there are
  out.theta2_rad = angle_rad_[1];
  out.depth_m = out.force_N = out.area_m2 = out.lambda_N_per_m2 = nan;
  return false;
}

const char* boardFaultName(devices::BoardStatus s) {
  switch (s) {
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

}  // namespace bioaware::runtime
