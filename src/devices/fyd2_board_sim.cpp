// The simulated FYD-2 board behind a pseudo-terminal, with fault injection.
#include "bioaware/devices/fyd2_board_sim.hpp"

#include <algorithm>

#include "bioaware/devices/pty.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace bioaware::devices {

using namespace fyd2;

SimulatedFyd2Board::SimulatedFyd2Board() {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
    const int e = errno;
    if (master_ >= 0) ::close(master_);
    throw std::runtime_error(std::string("SimulatedFyd2Board: no pseudo-terminal: ") + std::strerror(e));
  }
  char name[128];
  if (::ptsname_r(master_, name, sizeof name) != 0) {
    ::close(master_);
    throw std::runtime_error("SimulatedFyd2Board: ptsname failed");
  }
  slave_path_ = name;
  // Raw on the slave's line discipline until the driver configures it itself (no echo of
  // replies back into the board).
  const int slave = ::open(name, O_RDWR | O_NOCTTY);
  if (slave >= 0) {
    termios tio{};
    if (::tcgetattr(slave, &tio) == 0) {
      ::cfmakeraw(&tio);
      ::tcsetattr(slave, TCSANOW, &tio);
    }
    ::close(slave);
  }
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  if (::pipe(wake_) != 0) {
    ::close(master_);
    throw std::runtime_error("SimulatedFyd2Board: pipe failed");
  }
  thread_ = std::thread([this] { serve(); });
}

SimulatedFyd2Board::~SimulatedFyd2Board() {
  const char stop = 'x';
  (void)!::write(wake_[1], &stop, 1);
  if (thread_.joinable()) thread_.join();
  if (master_ >= 0) ::close(master_);
  ::close(wake_[0]);
  ::close(wake_[1]);
}

void SimulatedFyd2Board::setFaults(const Fyd2SimFaults& faults) {
  std::lock_guard<std::mutex> lock(mutex_);
  faults_ = faults;
}

void SimulatedFyd2Board::setLoad_g(double grams) {
  std::lock_guard<std::mutex> lock(mutex_);
  load_g_ = grams;
}

Fyd2SimState SimulatedFyd2Board::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

void SimulatedFyd2Board::disconnect() {
  // The board's thread owns every use of the master fd; ask it to close and wait until it has.
  const char hangup = 'd';
  (void)!::write(wake_[1], &hangup, 1);
  std::unique_lock<std::mutex> lock(mutex_);
  closed_.wait_for(lock, std::chrono::seconds(5), [this] { return master_ < 0; });
}

void SimulatedFyd2Board::serve() {
  FrameParser parser;
  std::uint64_t bad_seen = 0;
  for (;;) {
    const int master = master_;  // only this thread changes it
    pollfd p[2] = {{wake_[0], POLLIN, 0}, {master, POLLIN, 0}};
    const int n = ::poll(p, master >= 0 ? 2 : 1, 20);
    if (n < 0 && errno != EINTR) return;
    if (p[0].revents) {
      char c = 'x';
      if (::read(wake_[0], &c, 1) != 1 || c == 'x') return;
      std::lock_guard<std::mutex> lock(mutex_);
      if (master_ >= 0) ::close(master_);
      master_ = -1;
      closed_.notify_all();
      continue;
    }
    if (master < 0 || n <= 0) continue;
    if (p[1].revents & POLLIN) {
      std::uint8_t buf[64];
      const ssize_t k = ::read(master, buf, sizeof buf);
      for (ssize_t i = 0; i < k; ++i) {
        parser.feed(buf[i], [&](const Frame& f) { handle(f); });
        if (parser.counters().bad_checksums > bad_seen) {
          bad_seen = parser.counters().bad_checksums;
          {
            std::lock_guard<std::mutex> lock(mutex_);
            ++state_.bad_frames;
          }
          Frame nack;
          nack.command = kNack;
          nack.length = 2;
          nack.payload[0] = 0;
          nack.payload[1] = kChecksum;
          send(nack);
        }
      }
    } else if (p[1].revents & (POLLHUP | POLLERR)) {
      // No slave open (the driver closed its port): wait for the next one without spinning.
      pollfd w{wake_[0], POLLIN, 0};
      if (::poll(&w, 1, 10) > 0) return;
    }
  }
}

void SimulatedFyd2Board::handle(const Frame& request) {
  Frame reply;
  reply.command = static_cast<std::uint8_t>(request.command | kReplyBit);
  auto nack = [&](NackCode code) {
    reply.command = kNack;
    reply.length = 2;
    reply.payload[0] = request.command;
    reply.payload[1] = code;
  };
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++state_.requests;
    switch (request.command) {
      case kPing:
        reply.length = 2;
        reply.payload[0] = kProtocolVersion;
        reply.payload[1] = 3;  // firmware version of the simulation
        break;
      case kSetPositions:
        if (request.length != 8) { nack(kBadLength); break; }
        for (int m = 0; m < 2; ++m) state_.target_counts[m] = getI32(request.payload.data() + 4 * m);
        state_.stopped = false;
        break;
      case kSetCurrents:
        if (request.length != 4) { nack(kBadLength); break; }
        for (int m = 0; m < 2; ++m) {
          const auto mA = static_cast<std::int16_t>(getU16(request.payload.data() + 2 * m));
          if (mA > 3000 || mA < -3000) { nack(kOutOfRange); break; }  // the board's own limit
          state_.current_mA[m] = mA;
        }
        if (reply.command != kNack) state_.stopped = false;
        break;
      case kReadEncoders:
        if (request.length != 0) { nack(kBadLength); break; }
        reply.length = 4;
        for (int m = 0; m < 2; ++m) {
          // The motors reach their targets at once; the encoder reads the angle modulo a turn.
          const int c = ((state_.target_counts[m] % 4096) + 4096) % 4096;
          putU16(reply.payload.data() + 2 * m, static_cast<std::uint16_t>(c));
        }
        break;
      case kReadLoadCell: {
        if (request.length != 0) { nack(kBadLength); break; }
        const bool over = load_g_ > 780.0;
        const double g = over ? 780.0 : (load_g_ < 0 ? 0.0 : load_g_);
        reply.length = 3;
        putU16(reply.payload.data(), static_cast<std::uint16_t>(std::lround(g * 10)));
        reply.payload[2] = over ? 1 : 0;
        break;
      }
      case kStop:
        state_.current_mA = {0, 0};
        state_.stopped = true;
        break;
      default:
        nack(kUnknownCommand);
    }
  }
  send(reply);
}

void SimulatedFyd2Board::send(const Frame& reply) {
  Fyd2SimFaults f;
  const int master = master_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    f = faults_;
    if (faults_.faulty_replies == 0) f = Fyd2SimFaults{};
    if (faults_.faulty_replies > 0) --faults_.faulty_replies;
  }
  if (f.silent || master < 0) return;
  if (f.reply_delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(f.reply_delay_ms));
  std::uint8_t out[3 * kMaxFrame + 64];
  // Noise with a stray start byte every fourth, the hardest case for the parser.
  std::size_t n = lineNoise(noise_, std::min(f.garbage_before, 64), kStartByte, out);
  if (f.stale_reply_first) {
    Frame stale;
    stale.command = static_cast<std::uint8_t>(kPing | kReplyBit);
    stale.length = 2;
    n += encode(stale, out + n, sizeof out - n);
  }
  const std::size_t start = n;
  n += encode(reply, out + n, sizeof out - n);
  if (f.corrupt_checksum) out[n - 1] ^= 0x01;
  if (f.partial_reply) n = start + (n - start) / 2;
  writeToPty(master, out, n, std::chrono::milliseconds(100));  // a host that stopped reading loses it
}

}  // namespace bioaware::devices
