// The XOR checksum and frame encoding of the qbrobotics serial protocol.
#include "bioaware/devices/qb_protocol.hpp"

namespace bioaware::devices::qb {

std::uint8_t checksum(const std::uint8_t* data, std::size_t n) {
  std::uint8_t x = 0;
  for (std::size_t i = 0; i < n; ++i) x ^= data[i];
  return x;
}

std::size_t encode(const Frame& frame, std::uint8_t* out, std::size_t capacity) {
  const std::size_t len = frame.length;
  if (len > kMaxPayload || capacity < len + kOverhead) return 0;
  out[0] = kHeaderByte;
  out[1] = kHeaderByte;
  out[2] = frame.id;
  out[3] = static_cast<std::uint8_t>(len + 2);  // command, payload, checksum
  out[4] = frame.command;
  for (std::size_t i = 0; i < len; ++i) out[5 + i] = frame.payload[i];
  out[5 + len] = checksum(out + 4, len + 1);
  return len + kOverhead;
}

}  // namespace bioaware::devices::qb
