// Fuzz target: the JSON request of `bioaware ftsense contact` ({"surface":SPEC,"wrenches":[...]},
// also the --surface SPEC of `ftsense stream`), read with the CLI's calls: surfaceFromJson,
// json::vector per wrench, detectContact. A contact found has a finite point, force and normal.
#include "bioaware/ftsense/contact.hpp"
#include "bioaware/ftsense/surface_json.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("ftsense_contact", [&] {
    const Json request = json::parse(fuzz::text(data, size), "stdin");
    const ftsense::Surface surface = ftsense::surfaceFromJson(json::member(request, "surface", ""), "surface");
    fuzz::requireFiniteJson(ftsense::surfaceToJson(surface), "surface round trip");
    ftsense::ContactOptions options;
    if (request.contains("min_force_N")) options.min_force_N = json::number(request["min_force_N"], "min_force_N");
    const Json& wrenches = json::member(request, "wrenches", "");
    if (!wrenches.is_array()) return;
    for (std::size_t i = 0; i < wrenches.size() && i < 16; ++i) {
      const Eigen::VectorXd v = json::vector(wrenches[i], "wrenches[" + std::to_string(i) + "]", 6);
      ftsense::Wrench w;
      w.f = v.head<3>();
      w.m = v.tail<3>();
      const ftsense::ContactResult r = ftsense::detectContact(surface, w, options);
      if (r.contact()) {
        fuzz::requireFinite(r.point, "contact point");
        fuzz::requireFinite(r.force, "contact force");
        fuzz::requireFinite(r.normal, "contact normal");
        fuzz::requireFinite(r.normal_torque, "normal torque");
      }
    }
  });
  return 0;
}
