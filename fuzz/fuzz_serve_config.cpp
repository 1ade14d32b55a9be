// Fuzz target: the YAML of a session's --config (`bioaware serve`, `bioaware bridge`:
// runtime::parseSessionConfig): every bad key, value or block ends in InputError, never
// "internal error".
#include "bioaware/runtime/session_config.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("serve_config", [&] {
    runtime::SessionConfig c;
    runtime::parseSessionConfig(fuzz::text(data, size), "serve.yaml", c);
    fuzz::require(c.rate_hz >= 1.0 && c.rate_hz <= 1000.0, "rate_hz within 1..1000");
    fuzz::require(c.device == "fyd2-sim" || c.device == "fyd-sim" || c.device == "fyd2-board", "a known device");
    if (c.device == "fyd2-board") fuzz::require(!c.serial.device.empty(), "a board has a serial port");
    if (c.vsa == "qbmove") fuzz::require(!c.qbmove.port.empty() && c.qbmove.id >= 1 && c.qbmove.id <= 255, "a qbmove has a port and an id");
    if (c.hand == "softhand") fuzz::require(!c.softhand.port.empty(), "a SoftHand has a port");
  });
  return 0;
}
