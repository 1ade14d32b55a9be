// The dashboard's WebSocket protocol (docs/dashboard.md): validation of every browser
// message into a Command, and the JSON the server sends (hello, samples, init, replies).
#pragma once

#include <string>
#include <vector>

#include "bioaware/core/json.hpp"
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
  enum class Kind { Command, Ping, Psy } kind = Kind::Command;
  runtime::Command command;
  std::string specimen;  ///< configure by specimen name (SS1..SS5), else empty
  PsyRequest psy;        ///< kind psy: a psy_start / psy_answer (Psychophysics page)
};

/// Validates one browser message: size, JSON object, "type", the keys each type allows,
/// their JSON types, finiteness, the token. Throws InputError(field, problem) otherwise.
/// Ranges against the device's limits are NOT checked here: the loop refuses those itself.
Message parseMessage(const std::string& text, const ProtocolContext& ctx);

/// Constant-time string comparison for the token.
bool sameToken(const std::string& a, const std::string& b);

/// {"type":"error","field":...,"error":...}
Json errorJson(const std::string& field, const std::string& problem);
/// {"type":"reply","id","command","accepted","reason"}
Json replyJson(const runtime::CommandReply& r);
/// The device the loop drives: name, kind, simulated, controller, link, finger, camera, rate.
Json deviceJson(const runtime::DeviceLoop& loop);
/// The first message to a client: device, model curves, specimens, limits, protocol.
Json helloJson(const runtime::DeviceLoop& loop, const softness::FydModel& fyd, bool token_required);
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
