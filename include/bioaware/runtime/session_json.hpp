// What both transports (the dashboard, the bridge) say about a session's devices: one JSON
// object per device (name, kind, simulated, controller, link, ...), as hello.devices and the
// bridge's summary list them.
#pragma once

#include "bioaware/core/json.hpp"
#include "bioaware/runtime/device_loop.hpp"
#include "bioaware/runtime/ft_source.hpp"
#include "bioaware/runtime/softhand_source.hpp"
#include "bioaware/runtime/vsa_replay.hpp"

namespace bioaware::runtime {

/// The device the loop drives: name, kind, simulated, controller, link, finger, camera,
/// cone_top_radius_mm, loop_rate_target_Hz.
Json deviceJson(const DeviceLoop& loop);
/// An F/T sensor: name, kind "ft", simulated, link, controller, frame_id (and rate_Hz of a simulation).
Json ftSourceJson(const FtSourceInfo& info);
/// A VSA: name, kind "vsa", simulated, controller, link, loop_rate_target_Hz.
Json vsaJson(const VsaInfo& info);
/// A hand: name, kind "hand", simulated, controller, link, loop_rate_target_Hz.
Json handJson(const HandInfo& info);

}  // namespace bioaware::runtime
