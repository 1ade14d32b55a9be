// The dashboard's WebSocket protocol (docs/dashboard.md): every browser message in the
// session's command language plus the Psychophysics page's, and the JSON the server sends
// (hello, samples, init; replies and errors are the command language's).
#pragma once

#include <string>
#include <vector>

#include "bioaware/core/json.hpp"
#include "bioaware/runtime/command_language.hpp"
#include "bioaware/runtime/device_loop.hpp"
#include "bioaware/server/psychophysics_session.hpp"
#include "bioaware/softness/fyd.hpp"

namespace bioaware::server {

struct ProtocolContext {
  std::string token;                 ///< empty: no token required
  std::size_t max_bytes = 4096;      ///< larger messages are refused
  const softness::FydModel* fyd = nullptr;  ///< the table 4.1 specimens
};

struct Message {
  enum class Kind { Command, Ping, Psy, Hand } kind = Kind::Command;
  runtime::Command command;
  std::string specimen;  ///< configure by specimen name (SS1..SS5), else empty
  PsyRequest psy;        ///< kind psy: a psy_start / psy_answer (Psychophysics page)
  double closure_percent = 0.0;  ///< kind hand: the SoftHand's closure, %
};

/// One browser message: the session's command language (runtime::parseCommand: size, JSON
/// object, "type", the keys each type allows, their JSON types, finiteness, the token) and the
/// dashboard's own psy_start / psy_answer (parsePsychophysics). Throws InputError(field,
/// problem). Ranges against the device's limits are NOT checked here: the loop refuses those.
Message parseMessage(const std::string& text, const ProtocolContext& ctx);

/// The first message to a client: device, devices (the session's, runtime::Session::devicesJson),
/// model curves, specimens, limits, protocol.
Json helloJson(const runtime::DeviceLoop& loop, const softness::FydModel& fyd, bool token_required, const Json& devices);
/// Initialization (ch. 4.1.4): a reference mapped onto the characterization curves: the
/// FYD crown position P_ref and the FYD-2 motor position theta_s vs indentation.
Json initializationJson(const softness::Fyd2Model& m, const softness::FydModel& fyd, runtime::ControlMode mode,
                        double reference_SI, const std::string& specimen);

/// Loop statistics and recording counters shown with every batch.
struct StreamStatus {
  double rate_hz = 0.0, worst_period_s = 0.0, worst_recent_s = 0.0;
  std::uint64_t ticks = 0, record_dropped = 0, stream_dropped = 0, recorded = 0;
  int clients = 0;
};
/// One ~60 Hz batch: columns of the samples (units in the names), the F(A) pairs formed,
/// the latest state and the VR cone (4.2)-(4.6) of the latest sample.
Json samplesJson(const std::vector<runtime::Sample>& batch, const runtime::Sample& last, const StreamStatus& st,
                 const runtime::DeviceLoop& loop);

}  // namespace bioaware::server
