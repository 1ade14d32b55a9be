// The session's devices as JSON objects.
#include "bioaware/runtime/session_json.hpp"

namespace bioaware::runtime {

Json deviceJson(const DeviceLoop& loop) {
  const DeviceInfo& d = loop.device().info();
  return Json{{"name", d.name}, {"kind", d.kind}, {"simulated", d.simulated}, {"controller", d.controller},
              {"link", d.link}, {"finger", d.finger}, {"camera", d.camera},
              {"cone_top_radius_mm", d.cone_top_radius_m * 1e3},
              {"loop_rate_target_Hz", loop.options().rate_hz}};
}

Json ftSourceJson(const FtSourceInfo& info) {
  Json j{{"name", info.name}, {"kind", "ft"}, {"simulated", info.simulated}, {"link", info.link},
         {"controller", "contact detection (6.14)-(6.16)"}, {"frame_id", info.frame_id}};
  if (info.rate_hz > 0.0) j["rate_Hz"] = info.rate_hz;
  return j;
}

Json vsaJson(const VsaInfo& info) {
  return Json{{"name", info.name}, {"kind", "vsa"}, {"simulated", info.simulated}, {"controller", info.controller},
              {"link", info.link}, {"loop_rate_target_Hz", info.rate_hz}};
}

Json handJson(const HandInfo& info) {
  return Json{{"name", info.name}, {"kind", "hand"}, {"simulated", info.simulated}, {"controller", info.controller},
              {"link", info.link}, {"loop_rate_target_Hz", info.rate_hz}};
}

}  // namespace bioaware::runtime
