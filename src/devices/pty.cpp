// The pseudo-terminal of a simulated serial device, and its symlink.
#include "bioaware/devices/pty.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "bioaware/core/error.hpp"

namespace bioaware::devices {

bool writeToPty(int fd, const std::uint8_t* data, std::size_t n, std::chrono::milliseconds give_up) {
  const auto end = std::chrono::steady_clock::now() + give_up;
  std::size_t done = 0;
  while (fd >= 0 && done < n && std::chrono::steady_clock::now() < end) {
    const ssize_t k = ::write(fd, data + done, n - done);
    if (k <= 0) {
      if (k < 0 && errno == EAGAIN) {
        pollfd p{fd, POLLOUT, 0};
        ::poll(&p, 1, 10);
        continue;
      }
      return false;
    }
    done += static_cast<std::size_t>(k);
  }
  return done == n;
}

std::size_t lineNoise(std::uint32_t& state, int n, std::uint8_t start_byte, std::uint8_t* out) {
  for (int i = 0; i < n; ++i) {
    state = state * 1103515245u + 12345u;
    out[i] = (i % 4 == 1) ? start_byte : static_cast<std::uint8_t>(state >> 16);
  }
  return std::size_t(n < 0 ? 0 : n);
}

PseudoTerminal::PseudoTerminal() {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
    const int e = errno;
    if (master_ >= 0) ::close(master_);
    master_ = -1;
    throw std::runtime_error(std::string("no pseudo-terminal: ") + std::strerror(e));
  }
  char name[128];
  if (::ptsname_r(master_, name, sizeof name) != 0) {
    ::close(master_);
    master_ = -1;
    throw std::runtime_error("ptsname failed");
  }
  slave_path_ = name;
  slave_ = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave_ >= 0) {
    termios tio{};
    if (::tcgetattr(slave_, &tio) == 0) {
      ::cfmakeraw(&tio);
      ::tcsetattr(slave_, TCSANOW, &tio);
    }
  }
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
}

PseudoTerminal::~PseudoTerminal() {
  unlink();
  hangup();
}

void PseudoTerminal::linkAs(const std::string& link) {
  if (link.empty()) throw InputError("link", "must be a path, got ''");
  struct stat st{};
  if (::lstat(link.c_str(), &st) == 0) {
    if (!S_ISLNK(st.st_mode)) throw InputError("link", showValue(link) + " exists and is no symlink: not replaced");
    if (::unlink(link.c_str()) != 0)
      throw InputError("link", "cannot replace the symlink " + showValue(link) + ": " + std::strerror(errno));
  }
  if (::symlink(slave_path_.c_str(), link.c_str()) != 0)
    throw InputError("link", "cannot create " + showValue(link) + ": " + std::strerror(errno));
  link_ = link;
}

void PseudoTerminal::unlink() {
  if (link_.empty()) return;
  // Only our own link: another simulator may have replaced it since.
  char target[256];
  const ssize_t n = ::readlink(link_.c_str(), target, sizeof target - 1);
  if (n > 0 && std::string(target, std::size_t(n)) == slave_path_) ::unlink(link_.c_str());
  link_.clear();
}

void PseudoTerminal::hangup() {
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
  master_ = slave_ = -1;
}

}  // namespace bioaware::devices
