// CRC-16/CCITT-FALSE and frame encoding of the FYD-2 board protocol.
#include "bioaware/devices/fyd2_board_protocol.hpp"

namespace bioaware::devices::fyd2 {

std::uint16_t crc16(const std::uint8_t* data, std::size_t n, std::uint16_t crc) {
  for (std::size_t i = 0; i < n; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (data[i] << 8));
    for (int b = 0; b < 8; ++b) {
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021) : static_cast<std::uint16_t>(crc << 1);
    }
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
