// Fuzz target: the qbrobotics serial byte stream (devices::qb::FrameParser, the driver's and the
// firmware simulator's). Every frame delivered re-encodes with its checksum; the parser's
// counters account for the frames; a valid frame appended after the noise is always found.
#include "bioaware/devices/qb_protocol.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;
using namespace bioaware::devices::qb;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FrameParser parser;
  std::uint64_t delivered = 0;
  std::uint8_t bytes[kMaxFrame];
  auto check = [&](const Frame& f) {
    ++delivered;
    fuzz::require(f.length <= kMaxPayload, "payload <= kMaxPayload bytes");
    const std::size_t n = encode(f, bytes, sizeof bytes);
    fuzz::require(n == f.length + kOverhead, "re-encodes");
    fuzz::require(checksum(bytes + 4, n - 5) == bytes[n - 1], "checksum holds");
  };
  for (std::size_t i = 0; i < size; ++i) parser.feed(data[i], check);
  // The line goes quiet: finish every partial frame (each abandon drops one false start byte).
  for (std::size_t k = 0; parser.midFrame() && k <= kMaxFrame * 2 + size; ++k) parser.abandon(check);
  fuzz::require(!parser.midFrame(), "abandon terminates");
  fuzz::require(parser.counters().frames == delivered, "frames counted");
  // A clean frame after the noise is delivered intact.
  Frame inputs;
  inputs.id = 9;
  inputs.command = kSetInputs;
  inputs.length = 4;
  putI16(inputs.payload.data(), 1234);
  putI16(inputs.payload.data() + 2, -4321);
  const std::size_t n = encode(inputs, bytes, sizeof bytes);
  bool found = false;
  for (std::size_t i = 0; i < n; ++i)
    parser.feed(bytes[i], [&](const Frame& f) { found |= f.id == 9 && f.command == kSetInputs && getI16(f.payload.data() + 2) == -4321; });
  fuzz::require(found, "a valid frame after noise is found");
  return 0;
}
