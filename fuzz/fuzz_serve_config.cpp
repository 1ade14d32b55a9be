// Fuzz target: the YAML of `bioaware serve --config` (apps/bioaware/serve_config.cpp, the
// CLI's own reader): every bad key, value or block ends in InputError, never "internal error".
#include "fuzz_util.hpp"
#include "serve_config.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("serve_config", [&] {
    cli::ServeConfig c;
    cli::parseServeConfig(yaml::loadString(fuzz::text(data, size), "serve.yaml"), c);
    fuzz::require(c.rate_hz >= 1.0 && c.rate_hz <= 1000.0, "rate_hz within 1..1000");
    fuzz::require(c.device == "fyd2-sim" || c.device == "fyd-sim" || c.device == "fyd2-board", "a known device");
    if (c.device == "fyd2-board") fuzz::require(!c.serial.device.empty(), "a board has a serial port");
  });
  return 0;
}
