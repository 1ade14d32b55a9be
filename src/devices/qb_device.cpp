// The qbrobotics device driver: bounded request/reply transactions over the framed protocol,
// the unanswered commands sent once, and GetInfo's unframed text read until the line is quiet.
#include "bioaware/devices/qb_device.hpp"

#include "bioaware/devices/frame_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace bioaware::devices {

const char* toString(QbStatus s) {
  switch (s) {
    case QbStatus::Ok: return "ok";
    case QbStatus::Timeout: return "timeout";
    case QbStatus::BadChecksum: return "bad_checksum";
    case QbStatus::ProtocolError: return "protocol_error";
    case QbStatus::InvalidArgument: return "invalid_argument";
    case QbStatus::Disconnected: return "disconnected";
    case QbStatus::IoError: return "io_error";
  }
  return "?";
}

namespace {

QbStatus qbFromIo(IoStatus s) {
  switch (s) {
    case IoStatus::Ok: return QbStatus::Ok;
    case IoStatus::Timeout: return QbStatus::Timeout;
    case IoStatus::Disconnected: return QbStatus::Disconnected;
    case IoStatus::Error: return QbStatus::IoError;
  }
  return QbStatus::IoError;
}

}  // namespace

QbStatus QbDevice::open(const QbSerialConfig& config) {
  if (config.id < 1 || config.id > 255 || config.position_resolution < 0 || config.position_resolution > 8)
    return QbStatus::InvalidArgument;
  config_ = config;
  if (config_.attempts < 1) config_.attempts = 1;
  parser_.reset();
  const IoStatus s = port_.open(config.port, config.baud);
  return s == IoStatus::Ok ? QbStatus::Ok : (s == IoStatus::Disconnected ? QbStatus::Disconnected : QbStatus::IoError);
}

bool QbDevice::setId(int id) {
  if (id < 1 || id > 255) return false;
  config_.id = id;
  return true;
}

qb::Frame QbDevice::request(std::uint8_t command) const {
  qb::Frame f;
  f.id = static_cast<std::uint8_t>(config_.id);
  f.command = command;
  return f;
}

QbStatus QbDevice::send(const qb::Frame& request) {
  if (!port_.isOpen()) return QbStatus::Disconnected;
  counters_.drained_bytes += port_.drainInput();
  std::array<std::uint8_t, qb::kMaxFrame> out;
  const std::size_t n = qb::encode(request, out.data(), out.size());
  ++counters_.commands_sent;
  return qbFromIo(port_.writeAll(out.data(), n, deadlineIn(config_.reply_timeout)));
}

QbStatus QbDevice::attempt(const qb::Frame& request, int reply_length, qb::Frame& reply) {
  // Stale input first (a late answer to an attempt that timed out), then the request.
  parser_.reset();
  if (const QbStatus w = send(request); w != QbStatus::Ok) return w;
  const Deadline deadline = deadlineIn(config_.reply_timeout);
  const std::uint64_t bad_before = parser_.counters().bad_checksums;
  QbStatus result = QbStatus::Timeout;
  bool done = false;
  auto on_frame = [&](const qb::Frame& f) {
    if (done) {
      ++counters_.stale_frames;
    } else if (f.id != request.id) {
      ++counters_.other_ids;  // another device on the bus (or our own request echoed back by none)
    } else if (f.command != request.command) {
      ++counters_.stale_frames;  // a reply to an earlier request
    } else {
      result = reply_length >= 0 && f.length != reply_length ? QbStatus::ProtocolError : QbStatus::Ok;
      if (result == QbStatus::Ok) reply = f;
      done = true;
    }
  };
  const IoStatus r = readFrames(port_, parser_, deadline, config_.inter_byte_gap, on_frame, [&] { return done; });
  if (r == IoStatus::Ok) return result;
  if (r == IoStatus::Timeout && parser_.counters().bad_checksums > bad_before) return QbStatus::BadChecksum;
  return qbFromIo(r);
}

QbStatus QbDevice::transact(const qb::Frame& request, int reply_length, qb::Frame& reply) {
  ++counters_.transactions;
  if (!port_.isOpen()) return QbStatus::Disconnected;
  QbStatus s = QbStatus::Timeout;
  for (int k = 0; k < config_.attempts; ++k) {
    s = attempt(request, reply_length, reply);
    if (s != QbStatus::Timeout && s != QbStatus::BadChecksum) break;
  }
  switch (s) {
    case QbStatus::Ok: ++counters_.ok; break;
    case QbStatus::Timeout: ++counters_.timeouts; break;
    case QbStatus::BadChecksum: ++counters_.bad_checksums; break;
    case QbStatus::ProtocolError: ++counters_.protocol_errors; break;
    default: break;
  }
  counters_.parser = parser_.counters();
  return s;
}

QbStatus QbDevice::ping() {
  qb::Frame rep;
  return transact(request(qb::kPing), 0, rep);
}

QbStatus QbDevice::getInfo(std::string& text) {
  ++counters_.transactions;
  qb::Frame req = request(qb::kGetInfo);
  req.length = 3;  // info type INFO_ALL (i16) and a zero byte, as commGetInfo sends
  qb::putI16(req.payload.data(), 0);
  req.payload[2] = 0;
  for (int k = 0; k < config_.attempts; ++k) {
    if (const QbStatus w = send(req); w != QbStatus::Ok) return w;
    std::string got;
    std::array<std::uint8_t, 256> in;
    // The first byte within the reply timeout, then everything until the line is quiet.
    Deadline wait = deadlineIn(config_.reply_timeout);
    for (;;) {
      std::size_t n = 0;
      const IoStatus r = port_.readSome(in.data(), in.size(), n, wait);
      if (r == IoStatus::Timeout) break;
      if (r != IoStatus::Ok) return qbFromIo(r);
      got.append(reinterpret_cast<const char*>(in.data()), n);
      if (got.size() > 4096) break;  // no firmware says more; a babbling line is cut here
      wait = deadlineIn(config_.info_quiet);
    }
    if (!got.empty()) {
      text = got;
      ++counters_.ok;
      return QbStatus::Ok;
    }
  }
  ++counters_.timeouts;
  return QbStatus::Timeout;
}

QbStatus QbDevice::activate(bool on) {
  qb::Frame req = request(qb::kActivate);
  req.length = 1;
  req.payload[0] = on ? qb::kActivateBoth : 0;
  if (const QbStatus s = send(req); s != QbStatus::Ok) return s;
  std::uint8_t state = 0;
  if (const QbStatus s = getActivation(state); s != QbStatus::Ok) return s;
  if (state != req.payload[0]) {
    ++counters_.protocol_errors;
    return QbStatus::ProtocolError;
  }
  return QbStatus::Ok;
}

QbStatus QbDevice::getActivation(std::uint8_t& state) {
  qb::Frame rep;
  const QbStatus s = transact(request(qb::kGetActivate), 1, rep);
  if (s == QbStatus::Ok) state = rep.payload[0];
  return s;
}

QbStatus QbDevice::sendPair(std::uint8_t command, std::int16_t first, std::int16_t second) {
  qb::Frame req = request(command);
  req.length = 4;
  qb::putI16(req.payload.data(), first);
  qb::putI16(req.payload.data() + 2, second);
  return send(req);
}

QbStatus QbDevice::setInputs(std::int16_t input1_ticks, std::int16_t input2_ticks) {
  return sendPair(qb::kSetInputs, input1_ticks, input2_ticks);
}

QbStatus QbDevice::getInputs(std::array<std::int16_t, 2>& ticks) {
  qb::Frame rep;
  const QbStatus s = transact(request(qb::kGetInputs), 4, rep);
  if (s == QbStatus::Ok) ticks = {qb::getI16(rep.payload.data()), qb::getI16(rep.payload.data() + 2)};
  return s;
}

namespace {

/// `n` positions from `p` (an even byte count of 2..8 checked by the caller).
void readPositions(const std::uint8_t* p, int n, QbPositions& out) {
  out.count = n;
  for (int i = 0; i < n; ++i) out.ticks[std::size_t(i)] = qb::getI16(p + 2 * i);
}

bool sensorBytes(int bytes) { return bytes >= 2 && bytes <= 2 * kQbMaxSensors && bytes % 2 == 0; }

}  // namespace

QbStatus QbDevice::getMeasurements(QbPositions& out) {
  qb::Frame rep;
  QbStatus s = transact(request(qb::kGetMeasurements), -1, rep);
  if (s == QbStatus::Ok && !sensorBytes(rep.length)) {
    ++counters_.protocol_errors;
    s = QbStatus::ProtocolError;
  }
  if (s == QbStatus::Ok) readPositions(rep.payload.data(), rep.length / 2, out);
  return s;
}

QbStatus QbDevice::getCurrents(std::array<std::int16_t, 2>& mA) {
  qb::Frame rep;
  const QbStatus s = transact(request(qb::kGetCurrents), 4, rep);
  if (s == QbStatus::Ok) mA = {qb::getI16(rep.payload.data()), qb::getI16(rep.payload.data() + 2)};
  return s;
}

QbStatus QbDevice::getCurrentsAndMeasurements(std::array<std::int16_t, 2>& mA, QbPositions& out) {
  qb::Frame rep;
  QbStatus s = transact(request(qb::kGetCurrAndMeas), -1, rep);
  if (s == QbStatus::Ok && !sensorBytes(rep.length - 4)) {
    ++counters_.protocol_errors;
    s = QbStatus::ProtocolError;
  }
  if (s == QbStatus::Ok) {
    mA = {qb::getI16(rep.payload.data()), qb::getI16(rep.payload.data() + 2)};
    readPositions(rep.payload.data() + 4, (rep.length - 4) / 2, out);
  }
  return s;
}

QbStatus QbDevice::setPositionAndStiffness(std::int16_t position_ticks, std::int16_t stiffness) {
  return sendPair(qb::kSetPosStiff, position_ticks, stiffness);
}

double qbTicksToRad(double ticks, int resolution) {
  const double per_turn = kQbTicksPerTurnAtResolution0 / double(1 << resolution);
  return ticks * (2.0 * std::numbers::pi / per_turn);
}

bool qbRadToTicks(double rad, int resolution, std::int16_t& ticks) {
  const double per_turn = kQbTicksPerTurnAtResolution0 / double(1 << resolution);
  const double t = std::round(rad * per_turn / (2.0 * std::numbers::pi));
  if (!(t >= -32768.0 && t <= 32767.0)) return false;  // NaN fails too
  ticks = static_cast<std::int16_t>(t);
  return true;
}

const char* qbKindFromInfo(const std::string& info) {
  auto has = [&](const char* word) {
    const std::string w = word;
    return std::search(info.begin(), info.end(), w.begin(), w.end(), [](char a, char b) {
             return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
           }) != info.end();
  };
  if (has("softhand")) return "softhand";
  if (has("qbmove")) return "qbmove";
  return "unknown";
}

}  // namespace bioaware::devices
