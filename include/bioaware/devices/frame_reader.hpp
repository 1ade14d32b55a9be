// The reply half of a framed serial transaction, for any byte-by-byte frame parser (the FYD-2
// board's, the qbrobotics devices'): bytes fed until the caller has its frame or the deadline,
// a frame cut by silence re-scanned as the noise it was.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>

#include "bioaware/devices/serial_port.hpp"

namespace bioaware::devices {

/// Reads from `port` into `parser` (feed / midFrame / abandon), calling `on_frame` for each
/// frame, until `done()` or `deadline`. In the middle of a frame it waits only `gap` for the
/// next byte: past it the partial frame's start was noise, and the parser re-scans what it had
/// swallowed (which may hold whole frames). Returns Ok once done(), else the read's status
/// (Timeout at the deadline, Disconnected, Error). Allocates nothing.
template <class Parser, class OnFrame, class Done>
IoStatus readFrames(SerialPort& port, Parser& parser, Deadline deadline, std::chrono::milliseconds gap, OnFrame&& on_frame,
                    Done&& done) {
  std::array<std::uint8_t, 64> in;
  while (!done()) {
    const bool mid = parser.midFrame();
    const Deadline wait = mid ? std::min(deadline, deadlineIn(gap)) : deadline;
    std::size_t got = 0;
    const IoStatus r = port.readSome(in.data(), in.size(), got, wait);
    if (r == IoStatus::Timeout && mid && std::chrono::steady_clock::now() < deadline) {
      while (parser.midFrame() && !done()) parser.abandon(on_frame);
      continue;
    }
    if (r != IoStatus::Ok) return r;
    for (std::size_t i = 0; i < got && !done(); ++i) parser.feed(in[i], on_frame);
  }
  return IoStatus::Ok;
}

}  // namespace bioaware::devices
