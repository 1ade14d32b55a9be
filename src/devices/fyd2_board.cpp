// The FYD-2 board driver: bounded request/reply transactions over the framed protocol.
#include "bioaware/devices/fyd2_board.hpp"

#include "bioaware/devices/frame_reader.hpp"

#include <algorithm>
#include <cmath>

namespace bioaware::devices {

using namespace fyd2;

const char* toString(BoardStatus s) {
  switch (s) {
    case BoardStatus::Ok: return "ok";
    case BoardStatus::Timeout: return "timeout";
    case BoardStatus::BadChecksum: return "bad checksum";
    case BoardStatus::Nack: return "nack";
    case BoardStatus::ProtocolError: return "protocol error";
    case BoardStatus::InvalidArgument: return "invalid argument";
    case BoardStatus::Disconnected: return "disconnected";
    case BoardStatus::IoError: return "i/o error";
  }
  return "?";
}

namespace {
BoardStatus fromIo(IoStatus s) {
  switch (s) {
    case IoStatus::Ok: return BoardStatus::Ok;
    case IoStatus::Timeout: return BoardStatus::Timeout;
    case IoStatus::Disconnected: return BoardStatus::Disconnected;
    case IoStatus::Error: return BoardStatus::IoError;
  }
  return BoardStatus::IoError;
}
}  // namespace

BoardStatus SerialFyd2Board::open(const Fyd2SerialConfig& config) {
  config_ = config;
  if (config_.attempts < 1) config_.attempts = 1;
  parser_.reset();
  const IoStatus s = port_.open(config.device, config.baud);
  return s == IoStatus::Ok ? BoardStatus::Ok : (s == IoStatus::Disconnected ? BoardStatus::Disconnected : BoardStatus::IoError);
}

BoardStatus SerialFyd2Board::attempt(const Frame& request, std::size_t reply_length, Frame& reply) {
  counters_.drained_bytes += port_.drainInput();
  parser_.reset();
  std::array<std::uint8_t, kMaxFrame> out;
  const std::size_t n = encode(request, out.data(), out.size());
  const Deadline deadline = deadlineIn(config_.reply_timeout);
  const IoStatus w = port_.writeAll(out.data(), n, deadline);
  if (w != IoStatus::Ok) return fromIo(w);

  const std::uint64_t bad_before = parser_.counters().bad_checksums;
  const std::uint8_t expected = static_cast<std::uint8_t>(request.command | kReplyBit);
  BoardStatus result = BoardStatus::Timeout;
  bool done = false;
  auto on_frame = [&](const Frame& f) {
    if (done) {
      ++counters_.stale_frames;  // after the answer: left for nobody
    } else if (f.command == expected) {
      if (f.length != reply_length) {
        result = BoardStatus::ProtocolError;
      } else {
        reply = f;
        result = BoardStatus::Ok;
      }
      done = true;
    } else if (f.command == kNack && f.length == 2 && (f.payload[0] == request.command || f.payload[0] == 0)) {
      counters_.last_nack_code = f.payload[1];
      result = f.payload[1] == kChecksum ? BoardStatus::BadChecksum : BoardStatus::Nack;
      done = true;
    } else {
      ++counters_.stale_frames;  // a late reply to an earlier, timed-out request
    }
  };
  const IoStatus r = readFrames(port_, parser_, deadline, config_.inter_byte_gap, on_frame, [&] { return done; });
  if (r == IoStatus::Ok) return result;
  if (r == IoStatus::Timeout && parser_.counters().bad_checksums > bad_before) return BoardStatus::BadChecksum;
  return fromIo(r);
}

BoardStatus SerialFyd2Board::transact(const Frame& request, std::size_t reply_length, Frame& reply) {
  ++counters_.transactions;
  if (!port_.isOpen()) return BoardStatus::Disconnected;
  BoardStatus s = BoardStatus::Timeout;
  for (int k = 0; k < config_.attempts; ++k) {
    s = attempt(request, reply_length, reply);
    if (s != BoardStatus::Timeout && s != BoardStatus::BadChecksum) break;
  }
  switch (s) {
    case BoardStatus::Ok: ++counters_.ok; break;
    case BoardStatus::Timeout: ++counters_.timeouts; break;
    case BoardStatus::BadChecksum: ++counters_.bad_checksums; break;
    case BoardStatus::Nack: ++counters_.nacks; break;
    case BoardStatus::ProtocolError: ++counters_.protocol_errors; break;
    default: break;
  }
  counters_.parser = parser_.counters();
  return s;
}

BoardStatus SerialFyd2Board::ping(std::uint8_t& protocol_version, std::uint8_t& firmware_version) {
  Frame req, rep;
  req.command = kPing;
  const BoardStatus s = transact(req, 2, rep);
  if (s == BoardStatus::Ok) {
    protocol_version = rep.payload[0];
    firmware_version = rep.payload[1];
  }
  return s;
}

BoardStatus SerialFyd2Board::setMotorPositions(const std::array<double, 2>& angle_rad) {
  Frame req, rep;
  req.command = kSetPositions;
  req.length = 8;
  for (int m = 0; m < 2; ++m) {
    if (!std::isfinite(angle_rad[m]) || std::abs(angle_rad[m]) > config_.max_angle_rad) return BoardStatus::InvalidArgument;
    const double counts = std::round(angle_rad[m] * kEncoderCounts / (2.0 * M_PI));
    putI32(req.payload.data() + 4 * m, static_cast<std::int32_t>(counts));
  }
  return transact(req, 0, rep);
}

BoardStatus SerialFyd2Board::setMotorCurrents(const std::array<double, 2>& current_A) {
  Frame req, rep;
  req.command = kSetCurrents;
  req.length = 4;
  for (int m = 0; m < 2; ++m) {
    if (!std::isfinite(current_A[m]) || std::abs(current_A[m]) > config_.max_current_A) return BoardStatus::InvalidArgument;
    const auto mA = static_cast<std::int16_t>(std::lround(current_A[m] * 1000.0));
    putU16(req.payload.data() + 2 * m, static_cast<std::uint16_t>(mA));
  }
  return transact(req, 0, rep);
}

BoardStatus SerialFyd2Board::readEncoders(EncoderReading& out) {
  Frame req, rep;
  req.command = kReadEncoders;
  const BoardStatus s = transact(req, 4, rep);
  if (s != BoardStatus::Ok) return s;
  EncoderReading r;
  for (int m = 0; m < 2; ++m) {
    r.counts[m] = getU16(rep.payload.data() + 2 * m);
    if (r.counts[m] >= kEncoderCounts) {  // a 12-bit encoder cannot say this
      ++counters_.protocol_errors;
      return BoardStatus::ProtocolError;
    }
    r.angle_rad[m] = r.counts[m] * (2.0 * M_PI / kEncoderCounts);
  }
  out = r;
  return BoardStatus::Ok;
}

BoardStatus SerialFyd2Board::readLoadCell(LoadCellReading& out) {
  Frame req, rep;
  req.command = kReadLoadCell;
  const BoardStatus s = transact(req, 3, rep);
  if (s != BoardStatus::Ok) return s;
  const std::uint16_t deci_g = getU16(rep.payload.data());
  if (deci_g > static_cast<std::uint16_t>(kLoadCellRange_g * 10)) {
    ++counters_.protocol_errors;
    return BoardStatus::ProtocolError;
  }
  LoadCellReading r;
  r.load_g = deci_g / 10.0;
  r.force_N = r.load_g * 1e-3 * kStandardGravity_m_per_s2;
  r.over_range = (rep.payload[2] & 0x01) != 0;
  out = r;
  return BoardStatus::Ok;
}

BoardStatus SerialFyd2Board::stop() {
  Frame req, rep;
  req.command = kStop;
  return transact(req, 0, rep);
}

}  // namespace bioaware::devices
