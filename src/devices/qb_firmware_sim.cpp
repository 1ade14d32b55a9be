// The qbrobotics firmware behind a pty: the parser, the command dispatch of the qbmove /
// SoftHand firmware (commProcess), the plant stepped in real time, and the link faults.
#include "bioaware/devices/qb_firmware_sim.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>

#include "bioaware/core/error.hpp"

namespace bioaware::devices {

namespace {

double steadyNow_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::int16_t asI16(std::int32_t v) { return static_cast<std::int16_t>(std::clamp(v, -32768, 32767)); }

/// Silence in the middle of a frame after which it is taken for noise, s (the driver's own
/// inter-byte gap: above the 16 ms latency timer of USB serial adapters).
constexpr double kInterByteGap_s = 0.020;

}  // namespace

QbFirmwareSim::QbFirmwareSim(std::unique_ptr<QbPlant> plant, int id) : plant_(std::move(plant)), id_(id) {
  if (id < 1 || id > 255) throw InputError("id", "must be a device id 1..255, got " + showValue(id));
  references_ = plant_->motorTicks();
}

QbFirmwareSim::~QbFirmwareSim() { stopThread(); }

void QbFirmwareSim::startThread() {
  if (thread_.joinable()) return;
  stop_thread_.store(false);
  thread_ = std::thread([this] { run(stop_thread_); });
}

void QbFirmwareSim::stopThread() {
  stop_thread_.store(true);
  if (thread_.joinable()) thread_.join();
}

void QbFirmwareSim::setFaults(const QbSimFaults& faults) {
  std::lock_guard<std::mutex> lock(mutex_);
  faults_ = faults;
}

void QbFirmwareSim::hangup() { hangup_.store(true); }

QbSimCounters QbFirmwareSim::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  QbSimCounters c = counters_;
  c.bad_checksums = parser_.counters().bad_checksums;
  c.garbage_bytes = parser_.counters().garbage_bytes;
  return c;
}

std::uint8_t QbFirmwareSim::activation() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return activation_;
}

std::array<std::int32_t, 2> QbFirmwareSim::references() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return references_;
}

double QbFirmwareSim::simulated_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return double(steps_) * plant_->step_s();
}

void QbFirmwareSim::advanceTo(double elapsed_s) {
  // At most 1 s of plant time per call, so a loop that fell behind keeps answering.
  const double dt = plant_->step_s();
  const auto target = static_cast<std::uint64_t>(elapsed_s / dt);
  std::uint64_t budget = static_cast<std::uint64_t>(1.0 / dt);
  std::lock_guard<std::mutex> lock(mutex_);
  while (steps_ < target && budget-- > 0) {
    plant_->step(activation_, references_);
    ++steps_;
    if (step_hook_) step_hook_(start_s_ + double(steps_) * dt);
  }
}

void QbFirmwareSim::setStepHook(std::function<void(double)> hook) {
  std::lock_guard<std::mutex> lock(mutex_);
  step_hook_ = std::move(hook);
}

void QbFirmwareSim::run(const std::atomic<bool>& stop) {
  const double t0 = steadyNow_s();
  double last_byte_s = t0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    start_s_ = t0 - double(steps_) * plant_->step_s();  // a second run() continues the plant's time
  }
  std::uint8_t buf[256];
  while (!stop.load(std::memory_order_acquire)) {
    if (hangup_.exchange(false)) pty_.hangup();
    const int master = pty_.master();
    if (master >= 0) {
      pollfd p{master, POLLIN, 0};
      const int n = ::poll(&p, 1, 1);
      if (n > 0 && (p.revents & POLLIN)) {
        const ssize_t k = ::read(master, buf, sizeof buf);
        last_byte_s = steadyNow_s();
        advanceTo(last_byte_s - start_s_);  // the plant as it is when the request arrives
        for (ssize_t i = 0; i < k; ++i) parser_.feed(buf[i], [this](const qb::Frame& f) { handle(f); });
      } else if (parser_.midFrame() && steadyNow_s() - last_byte_s > kInterByteGap_s) {
        // The line went quiet in the middle of a frame: its header was noise (or the frame was
        // cut). Re-scan what came after it, which may hold whole frames.
        while (parser_.midFrame()) parser_.abandon([this](const qb::Frame& f) { handle(f); });
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    advanceTo(steadyNow_s() - start_s_);
  }
}

void QbFirmwareSim::handle(const qb::Frame& f) {
  QbSimFaults faults;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (f.id != id_) {  // another device's frame on the bus: not ours to answer
      ++counters_.other_ids;
      return;
    }
    faults = faults_;
    const bool active = faults_.count != 0 && (faults_.silent || faults_.drop_requests || faults_.corrupt_replies || faults_.garbage_before > 0);
    if (!active) faults = QbSimFaults{};
    if (active && faults_.count > 0) --faults_.count;
    if (faults.silent || faults.drop_requests) {
      ++counters_.faulted;
      return;
    }
  }
  qb::Frame out;
  out.id = static_cast<std::uint8_t>(id_);
  out.command = f.command;
  bool answer = true, known = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto clampRef = [this](std::array<std::int32_t, 2> r) {
      const auto lim = plant_->referenceLimits();
      for (int m = 0; m < 2; ++m) r[std::size_t(m)] = std::clamp(r[std::size_t(m)], -lim[std::size_t(m)], lim[std::size_t(m)]);
      return r;
    };
    switch (f.command) {
      case qb::kPing:
        break;
      case qb::kGetInfo:
        answer = false;  // answered below, as text
        break;
      case qb::kActivate:
        if (f.length != 1) { known = false; break; }
        // As the firmware: switching on holds the motors where they are (the reference becomes
        // the measured position), so inputs sent while off are not jumped to.
        if ((f.payload[0] & 3) != 0 && activation_ == 0) references_ = plant_->motorTicks();
        activation_ = f.payload[0] & 3;
        answer = false;
        break;
      case qb::kGetActivate:
        out.length = 1;
        out.payload[0] = activation_;
        break;
      case qb::kSetInputs:
        if (f.length != 4) { known = false; break; }
        references_ = clampRef({qb::getI16(f.payload.data()), qb::getI16(f.payload.data() + 2)});
        answer = false;
        break;
      case qb::kGetInputs:
        out.length = 4;
        qb::putI16(out.payload.data(), asI16(references_[0]));
        qb::putI16(out.payload.data() + 2, asI16(references_[1]));
        break;
      case qb::kGetMeasurements: {
        const int n = plant_->sensors();
        std::int16_t m[4] = {0, 0, 0, 0};
        plant_->measurements(m);
        out.length = static_cast<std::uint8_t>(2 * n);
        for (int i = 0; i < n; ++i) qb::putI16(out.payload.data() + 2 * i, m[i]);
        break;
      }
      case qb::kGetCurrents: {
        const auto c = plant_->currents_mA();
        out.length = 4;
        qb::putI16(out.payload.data(), c[0]);
        qb::putI16(out.payload.data() + 2, c[1]);
        break;
      }
      case qb::kGetCurrAndMeas: {
        const auto c = plant_->currents_mA();
        const int n = plant_->sensors();
        std::int16_t m[4] = {0, 0, 0, 0};
        plant_->measurements(m);
        out.length = static_cast<std::uint8_t>(4 + 2 * n);
        qb::putI16(out.payload.data(), c[0]);
        qb::putI16(out.payload.data() + 2, c[1]);
        for (int i = 0; i < n; ++i) qb::putI16(out.payload.data() + 4 + 2 * i, m[i]);
        break;
      }
      case qb::kSetPosStiff: {
        std::array<std::int32_t, 2> r{};
        if (f.length != 4 || !plant_->positionAndStiffness(qb::getI16(f.payload.data()), qb::getI16(f.payload.data() + 2), r)) {
          known = false;
          break;
        }
        references_ = clampRef(r);
        answer = false;
        break;
      }
      default:
        known = false;
    }
    if (!known) {
      ++counters_.unknown;  // the firmware ignores it: no reply
      return;
    }
    ++counters_.served;
    if (faults.corrupt_replies || faults.garbage_before > 0) ++counters_.faulted;
  }
  if (f.command == qb::kGetInfo) {
    const std::string text = std::string("bioaware firmware simulator: ") + plant_->kind() + "\r\nDEVICE INFO\r\nID: " +
                             std::to_string(id_) + "\r\n" + plant_->describe();
    write(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
    return;
  }
  if (!answer) return;
  std::uint8_t bytes[qb::kMaxFrame + 64];
  std::size_t n = lineNoise(noise_, std::min(faults.garbage_before, 64), qb::kHeaderByte, bytes);
  n += qb::encode(out, bytes + n, sizeof bytes - n);
  if (faults.corrupt_replies) bytes[n - 1] ^= 0x01;
  write(bytes, n);
}

void QbFirmwareSim::write(const std::uint8_t* data, std::size_t n) {
  // A host that stopped reading fills the pty's buffer: the reply is lost after 100 ms, as on
  // a line, instead of stalling the firmware's loop.
  writeToPty(pty_.master(), data, n, std::chrono::milliseconds(100));
}

}  // namespace bioaware::devices
