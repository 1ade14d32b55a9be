// FYD-2 board protocol: the CRC-16/CCITT-FALSE of a full frame against Boost.CRC on the same bytes.
#include <boost/crc.hpp>
#include <random>
#include <vector>

#include "bioaware/devices/fyd2_board_protocol.hpp"
#include "paired.hpp"

namespace bioaware::bench {

void registerFyd2Board() {
  using namespace bioaware::devices::fyd2;
  static const std::vector<std::uint8_t> frame = [] {
    std::mt19937 rng(1);
    std::vector<std::uint8_t> f(kMaxPayload + 2);  // length, command, payload: what the CRC covers
    for (auto& b : f) b = static_cast<std::uint8_t>(rng());
    return f;
  }();
  add({"devices/fyd2_crc16_frame", "Boost.CRC 1.74 (crc_ccitt_type)",
       [](benchmark::State& state) {
         for (auto _ : state) benchmark::DoNotOptimize(crc16(frame.data(), frame.size()));
       },
       [](benchmark::State& state) {
         for (auto _ : state) {
           boost::crc_ccitt_type crc;
           crc.process_bytes(frame.data(), frame.size());
           benchmark::DoNotOptimize(crc.checksum());
         }
       },
       {}});
}

}  // namespace bioaware::bench
