// The termios serial port on a bare pseudo-terminal: bytes pass both ways, and a read with
// nothing to read, a write nobody drains, and a hangup all return by their deadline.
#include "bioaware/devices/serial_port.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <vector>

#include "devices/serial_watchdog.hpp"

using namespace bioaware::devices;
using namespace std::chrono_literals;

namespace {

/// A pty whose master side the test drives by hand.
struct Pty {
  Pty() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master >= 0 && ::grantpt(master) == 0 && ::unlockpt(master) == 0) {
      char name[128];
      if (::ptsname_r(master, name, sizeof name) == 0) slave = name;
    }
  }
  ~Pty() {
    if (master >= 0) ::close(master);
  }
  int master = -1;
  std::string slave;
};

}  // namespace

TEST(SerialPort, BytesPassBothWays) {
  test::Watchdog watchdog(std::chrono::seconds(10));
  Pty pty;
  ASSERT_FALSE(pty.slave.empty());
  SerialPort port;
  ASSERT_EQ(port.open(pty.slave, 115200), IoStatus::Ok) << port.lastError();
  const std::uint8_t out[] = {0xA5, 0x00, 0x0D, 0x0A, 0x11, 0x13};  // CR, LF, XON, XOFF pass raw
  ASSERT_EQ(port.writeAll(out, sizeof out, deadlineIn(500ms)), IoStatus::Ok);
  std::uint8_t got_master[16];
  std::size_t n = 0;
  for (int k = 0; k < 50 && n < sizeof out; ++k) {
    const ssize_t r = ::read(pty.master, got_master + n, sizeof got_master - n);
    if (r > 0) n += static_cast<std::size_t>(r);
    else ::usleep(2000);
  }
  ASSERT_EQ(n, sizeof out);
  EXPECT_EQ(std::vector<std::uint8_t>(got_master, got_master + n), std::vector<std::uint8_t>(out, out + sizeof out));
  ASSERT_EQ(::write(pty.master, out, sizeof out), static_cast<ssize_t>(sizeof out));
  std::vector<std::uint8_t> back;
  while (back.size() < sizeof out) {
    std::uint8_t in[16];
    std::size_t got = 0;
    ASSERT_EQ(port.readSome(in, sizeof in, got, deadlineIn(500ms)), IoStatus::Ok);
    back.insert(back.end(), in, in + got);
  }
  EXPECT_EQ(back, std::vector<std::uint8_t>(out, out + sizeof out));
  EXPECT_EQ(port.drainInput(), 0u);
}

TEST(SerialPort, ReadWithNothingToReadTimesOut) {
  test::Watchdog watchdog(std::chrono::seconds(10));
  Pty pty;
  SerialPort port;
  ASSERT_EQ(port.open(pty.slave, 9600), IoStatus::Ok) << port.lastError();
  std::uint8_t in[8];
  std::size_t got = 99;
  EXPECT_EQ(port.readSome(in, sizeof in, got, deadlineIn(30ms)), IoStatus::Timeout);
  EXPECT_EQ(got, 0u);
  EXPECT_EQ(port.readSome(in, sizeof in, got, deadlineIn(0ms)), IoStatus::Timeout);  // a past deadline
}

TEST(SerialPort, WriteNobodyDrainsTimesOut) {
  test::Watchdog watchdog(std::chrono::seconds(10));
  Pty pty;
  SerialPort port;
  ASSERT_EQ(port.open(pty.slave, 115200), IoStatus::Ok) << port.lastError();
  const std::vector<std::uint8_t> big(4 << 20, 0x55);  // far more than the pty buffers
  EXPECT_EQ(port.writeAll(big.data(), big.size(), deadlineIn(200ms)), IoStatus::Timeout);
}

TEST(SerialPort, HangupIsDisconnected) {
  test::Watchdog watchdog(std::chrono::seconds(10));
  Pty pty;
  SerialPort port;
  ASSERT_EQ(port.open(pty.slave, 115200), IoStatus::Ok) << port.lastError();
  ::close(pty.master);
  pty.master = -1;
  std::uint8_t in[8];
  std::size_t got = 0;
  EXPECT_EQ(port.readSome(in, sizeof in, got, deadlineIn(500ms)), IoStatus::Disconnected);
  const std::uint8_t b = 1;
  EXPECT_EQ(port.writeAll(&b, 1, deadlineIn(500ms)), IoStatus::Disconnected);
  port.close();
  EXPECT_FALSE(port.isOpen());
  EXPECT_EQ(port.readSome(in, sizeof in, got, deadlineIn(10ms)), IoStatus::Disconnected);
}

TEST(SerialPort, MoveKeepsTheDescriptor) {
  test::Watchdog watchdog(std::chrono::seconds(10));
  Pty pty;
  SerialPort a;
  ASSERT_EQ(a.open(pty.slave, 115200), IoStatus::Ok);
  SerialPort b(std::move(a));
  EXPECT_FALSE(a.isOpen());
  EXPECT_TRUE(b.isOpen());
  SerialPort c;
  c = std::move(b);
  EXPECT_TRUE(c.isOpen());
  EXPECT_FALSE(b.isOpen());
}
