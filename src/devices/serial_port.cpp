// termios serial port with poll-bounded non-blocking I/O.
#include "bioaware/devices/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace bioaware::devices {
namespace {

bool speedOf(int baud, speed_t& speed) {
  switch (baud) {
    case 9600: speed = B9600; return true;
    case 19200: speed = B19200; return true;
    case 38400: speed = B38400; return true;
    case 57600: speed = B57600; return true;
    case 115200: speed = B115200; return true;
    case 230400: speed = B230400; return true;
    case 460800: speed = B460800; return true;
    case 921600: speed = B921600; return true;
    default: return false;
  }
}

int msUntil(Deadline deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  if (left.count() <= 0) return 0;
  return left.count() > 60000 ? 60000 : static_cast<int>(left.count()) + 1;  // +1: never wake early
}

}  // namespace

const char* toString(IoStatus s) {
  switch (s) {
    case IoStatus::Ok: return "ok";
    case IoStatus::Timeout: return "timeout";
    case IoStatus::Disconnected: return "disconnected";
    case IoStatus::Error: return "error";
  }
  return "?";
}

SerialPort::~SerialPort() { close(); }

SerialPort::SerialPort(SerialPort&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), last_errno_(other.last_errno_), last_error_(std::move(other.last_error_)) {}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
    last_errno_ = other.last_errno_;
    last_error_ = std::move(other.last_error_);
  }
  return *this;
}

IoStatus SerialPort::open(const std::string& path, int baud) {
  close();
  speed_t speed;
  if (!speedOf(baud, speed)) {
    last_error_ = "unsupported baud rate " + std::to_string(baud) + " (9600 .. 921600)";
    return IoStatus::Error;
  }
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    last_errno_ = errno;
    last_error_ = "cannot open '" + path + "': " + std::strerror(last_errno_);
    return IoStatus::Error;
  }
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) {
    last_errno_ = errno;
    last_error_ = "'" + path + "' is not a serial port: " + std::strerror(last_errno_);
    close();
    return IoStatus::Error;
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  tio.c_cflag = (tio.c_cflag & ~CSIZE) | CS8;
  tio.c_iflag &= ~(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0) {
    last_errno_ = errno;
    last_error_ = "cannot configure '" + path + "': " + std::strerror(last_errno_);
    close();
    return IoStatus::Error;
  }
  ::tcflush(fd_, TCIOFLUSH);
  last_error_.clear();
  return IoStatus::Ok;
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

IoStatus SerialPort::waitFor(short events, Deadline deadline) {
  for (;;) {
    pollfd p{fd_, events, 0};
    const int r = ::poll(&p, 1, msUntil(deadline));
    if (r < 0) {
      if (errno == EINTR) continue;
      last_errno_ = errno;
      return IoStatus::Error;
    }
    if (r == 0) return IoStatus::Timeout;
    if (p.revents & events) return IoStatus::Ok;  // data first: read what is left before a hangup
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) return IoStatus::Disconnected;
  }
}

IoStatus SerialPort::writeAll(const std::uint8_t* data, std::size_t n, Deadline deadline) {
  if (fd_ < 0) return IoStatus::Disconnected;
  std::size_t done = 0;
  while (done < n) {
    if (std::chrono::steady_clock::now() >= deadline) return IoStatus::Timeout;
    const IoStatus w = waitFor(POLLOUT, deadline);
    if (w != IoStatus::Ok) return w;
    const ssize_t k = ::write(fd_, data + done, n - done);
    if (k < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      last_errno_ = errno;
      return (errno == EIO || errno == EPIPE || errno == ENXIO) ? IoStatus::Disconnected : IoStatus::Error;
    }
    done += static_cast<std::size_t>(k);
  }
  return IoStatus::Ok;
}

IoStatus SerialPort::readSome(std::uint8_t* out, std::size_t capacity, std::size_t& got, Deadline deadline) {
  got = 0;
  if (fd_ < 0) return IoStatus::Disconnected;
  for (;;) {
    if (std::chrono::steady_clock::now() >= deadline) return IoStatus::Timeout;
    const IoStatus w = waitFor(POLLIN, deadline);
    if (w != IoStatus::Ok) return w;
    const ssize_t k = ::read(fd_, out, capacity);
    if (k > 0) {
      got = static_cast<std::size_t>(k);
      return IoStatus::Ok;
    }
    if (k == 0) return IoStatus::Disconnected;  // end of file: the other end is gone
    if (errno == EAGAIN || errno == EINTR) continue;
    last_errno_ = errno;
    return (errno == EIO || errno == ENXIO) ? IoStatus::Disconnected : IoStatus::Error;
  }
}

std::size_t SerialPort::drainInput() {
  if (fd_ < 0) return 0;
  std::size_t total = 0;
  std::uint8_t buf[64];
  for (;;) {
    const ssize_t k = ::read(fd_, buf, sizeof buf);
    if (k <= 0) break;
    total += static_cast<std::size_t>(k);
  }
  return total;
}

}  // namespace bioaware::devices
