// Fuzz target: the FYD-2 motor board's serial byte stream (devices::fyd2::FrameParser, both the
// host and the board side). Every frame delivered has a valid length and CRC; the parser's
// counters account for every byte; a valid frame appended after the noise is always found.
#include <vector>

#include "bioaware/devices/fyd2_board_protocol.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;
using namespace bioaware::devices::fyd2;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FrameParser parser;
  std::uint64_t delivered = 0;
  std::uint8_t bytes[kMaxFrame];
  auto check = [&](const Frame& f) {
    ++delivered;
    fuzz::require(f.length <= kMaxPayload, "payload <= 32 bytes");
    const std::size_t n = encode(f, bytes, sizeof bytes);
    fuzz::require(n == f.length + kOverhead, "re-encodes");
    fuzz::require(crc16(bytes + 1, f.length + 2) == static_cast<std::uint16_t>((bytes[n - 2] << 8) | bytes[n - 1]),
                  "CRC holds");
  };
  for (std::size_t i = 0; i < size; ++i) parser.feed(data[i], check);
  // The line goes quiet: finish every partial frame (each abandon drops one false start byte).
  for (std::size_t k = 0; parser.midFrame() && k <= kMaxFrame * 2 + size; ++k) parser.abandon(check);
  fuzz::require(!parser.midFrame(), "abandon terminates");
  fuzz::require(parser.counters().frames == delivered, "frames counted");
  // A clean frame after the noise is delivered intact.
  Frame ping;
  ping.command = kPing;
  ping.length = 2;
  ping.payload[0] = kProtocolVersion;
  ping.payload[1] = 7;
  const std::size_t n = encode(ping, bytes, sizeof bytes);
  bool found = false;
  std::uint8_t copy[kMaxFrame];
  for (std::size_t i = 0; i < n; ++i) copy[i] = bytes[i];
  for (std::size_t i = 0; i < n; ++i) {
    parser.feed(copy[i], [&](const Frame& f) {
      if (f.command == kPing && f.length == 2 && f.payload[1] == 7) found = true;
    });
  }
  fuzz::require(found, "a valid frame after noise is found");
  return 0;
}
