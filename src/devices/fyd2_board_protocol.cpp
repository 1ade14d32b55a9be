// CRC-16/CCITT-FALSE and frame encoding of the FYD-2 board protocol.
#include "bioaware/devices/fyd2_board_protocol.hpp"

namespace bioaware::devices::fyd2 {

namespace {

/// The CRC of each byte value shifted through the register (polynomial 0x1021, MSB first).
constexpr std::array<std::uint16_t, 256> makeTable() {
  std::array<std::uint16_t, 256> t{};
  for (int v = 0; v < 256; ++v) {
    std::uint16_t crc = static_cast<std::uint16_t>(v << 8);
    for (int b = 0; b < 8; ++b) {
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021) : static_cast<std::uint16_t>(crc << 1);
    }
    t[v] = crc;
  }
  return t;
}
constexpr auto kCrcTable = makeTable();

}  // namespace

std::uint16_t crc16(const std::uint8_t* data, std::size_t n, std::uint16_t crc) {
  for (std::size_t i = 0; i < n; ++i) {
    crc = static_cast<std::uint16_t>((crc << 8) ^ kCrcTable[((crc >> 8) ^ data[i]) & 0xFF]);
  }
  return crc;
}

std::size_t encode(const Frame& frame, std::uint8_t* out, std::size_t capacity) {
  const std::size_t len = frame.length;
  if (len > kMaxPayload || capacity < len + kOverhead) return 0;
  out[0] = kStartByte;
  out[1] = static_cast<std::uint8_t>(len);
  out[2] = frame.command;
  for (std::size_t i = 0; i < len; ++i) out[3 + i] = frame.payload[i];
  const std::uint16_t crc = crc16(out + 1, len + 2);
  out[3 + len] = static_cast<std::uint8_t>(crc >> 8);
  out[4 + len] = static_cast<std::uint8_t>(crc & 0xFF);
  return len + kOverhead;
}

}  // namespace bioaware::devices::fyd2
