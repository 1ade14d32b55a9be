// Fuzz target: Net F/T UDP packets (devices::decodeRecords, decodeRequest) and the HOST:PORT
// option (parseHostPort). Decoded records re-encode to the same bytes.
#include <algorithm>
#include <cstring>
#include <vector>

#include "bioaware/devices/netft.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;
using namespace bioaware::devices;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  RdtRecord records[kRdtMaxRecordsPerPacket];
  const int n = decodeRecords(data, size, records, kRdtMaxRecordsPerPacket);
  if (n >= 0) {
    fuzz::require(n >= 1 && n <= kRdtMaxRecordsPerPacket, "record count in 1..40");
    fuzz::require(static_cast<std::size_t>(n) * kRdtRecordBytes == size, "records fill the packet");
    std::uint8_t out[kRdtRecordBytes];
    for (int i = 0; i < n; ++i) {
      encodeRecord(records[i], out);
      fuzz::require(std::memcmp(out, data + i * kRdtRecordBytes, kRdtRecordBytes) == 0, "record round trip");
    }
  }
  std::uint16_t command = 0;
  std::uint32_t samples = 0;
  if (decodeRequest(data, size, command, samples)) {
    fuzz::require(size == kRdtRequestBytes, "a request is 8 bytes");
    const auto again = encodeRequest(static_cast<RdtCommand>(command), samples);
    fuzz::require(std::memcmp(again.data(), data, kRdtRequestBytes) == 0, "request round trip");
  }
  fuzz::guard("netft_host_port", [&] {
    NetFtConfig cfg;
    parseHostPort(fuzz::text(data, std::min<std::size_t>(size, 64)), "--sensor", cfg);
    fuzz::require(!cfg.host.empty(), "a host");
  });
  return 0;
}
