// A pseudo-terminal for a simulated serial device: the master side the simulation reads and
// writes, the slave side (/dev/pts/N, optionally reached through a symlink) a driver opens.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

namespace bioaware::devices {

/// Writes `n` bytes to the non-blocking master `fd`, waiting while the pty's buffer is full
/// for at most `give_up` (a host that stopped reading: the rest is lost, as on a line, and
/// the simulated device's loop goes on). false when not all were written.
bool writeToPty(int fd, const std::uint8_t* data, std::size_t n, std::chrono::milliseconds give_up);

/// `n` bytes of line noise from the linear congruential `state`, every fourth one (from the
/// second) the protocol's `start_byte`: the hardest noise for a parser. Returns n.
std::size_t lineNoise(std::uint32_t& state, int n, std::uint8_t start_byte, std::uint8_t* out);

class PseudoTerminal {
 public:
  /// Opens a pty (posix_openpt), puts the slave's line discipline in raw mode (no echo of the
  /// device's replies back into it) and keeps one slave descriptor open, so that the master
  /// reads no hangup between two drivers. The master is non-blocking. Throws
  /// std::runtime_error when the system has no ptys.
  PseudoTerminal();
  ~PseudoTerminal();  ///< closes both sides and removes the link
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  /// The slave's path (/dev/pts/N).
  const std::string& slavePath() const { return slave_path_; }
  /// `link` made a symlink to the slave. An existing symlink there is replaced (a simulator
  /// killed before it could remove its own); any other file is refused. Throws
  /// InputError("link", ...) naming the path when it cannot be made.
  void linkAs(const std::string& link);
  /// The link's path ("" when none).
  const std::string& link() const { return link_; }
  /// Removes the link (idempotent).
  void unlink();
  /// The master's descriptor (-1 once closed).
  int master() const { return master_; }
  /// Closes both sides: a driver's next read or write sees a hangup (the cable pulled).
  void hangup();

 private:
  int master_ = -1, slave_ = -1;
  std::string slave_path_, link_;
};

}  // namespace bioaware::devices
