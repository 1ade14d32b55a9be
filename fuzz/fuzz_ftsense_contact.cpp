// Fuzz target: the JSON request of `bioaware ftsense contact`, through the very function the
// CLI calls (ftsense::contactRequest): bad input ends in InputError only (never "internal
// error"); an accepted result is finite, a contact found has a finite point, force and normal.
#include "bioaware/ftsense/json.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("ftsense_contact", [&] {
    const Json request = json::parse(fuzz::text(data, size), "stdin");
    // Bounded work per input: the CLI takes any number of wrenches, the fuzzer needs not.
    if (request.is_object() && request.contains("wrenches") && request["wrenches"].is_array() && request["wrenches"].size() > 16) return;
    const Json out = ftsense::contactRequest(request);
    fuzz::requireFiniteJson(out, "contact results");
    fuzz::require(out["results"].size() == request["wrenches"].size(), "one result per wrench");
  });
  return 0;
}
