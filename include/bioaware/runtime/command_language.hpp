// The command language of a session, the same from the dashboard's WebSocket and the bridge's
// command topic: every message validated into a typed Command (start, stop, reset, configure,
// press, manual), a ping, a hand closure, or a type the transport handles itself.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bioaware/core/json.hpp"
#include "bioaware/runtime/device_loop.hpp"
#include "bioaware/softness/fyd.hpp"

namespace bioaware::runtime {

struct CommandContext {
  std::string token;                 ///< empty: no token required
  std::size_t max_bytes = 4096;      ///< larger messages are refused
  const softness::FydModel* fyd = nullptr;  ///< the table 4.1 specimens (configure by name)
  /// Control message types the transport handles itself (the dashboard's psy_start,
  /// psy_answer): type, id and token are checked here, the rest is the transport's.
  std::vector<std::string> extensions;
};

struct CommandMessage {
  enum class Kind { Command, Ping, Hand, Extension } kind = Kind::Command;
  Command command;          ///< its id is every kind's id
  std::string specimen;     ///< configure by specimen name (SS1..SS5), else empty
  double closure_percent = 0.0;  ///< hand: the SoftHand's closure, % (its range is the hand's to check)
  std::string type;         ///< the message's "type"
  Json body;                ///< extension: the whole message
};

/// Validates one message: size, JSON object, "type", the keys each type allows, their JSON
/// types, finiteness, the token (every control message but stop and ping). Throws
/// InputError(field, problem) otherwise. Ranges against the device's limits are NOT checked
/// here: the loop refuses those itself (DeviceLoop::refuse).
CommandMessage parseCommand(const std::string& text, const CommandContext& ctx);

/// Constant-time string comparison for the token.
bool sameToken(const std::string& a, const std::string& b);

/// {"type":"error","field":...,"error":...}
Json errorJson(const std::string& field, const std::string& problem);
/// {"type":"reply","id","command","accepted","reason"}
Json replyJson(const CommandReply& r);
/// The same, a refusal beyond the device's limits stating them ("stiffness 1.5 N/mm beyond
/// the device's 0.0203–1.2 N/mm"): the loop's reason is a literal, the numbers are added here.
Json replyJson(const CommandReply& r, const DeviceLimits& limits);

}  // namespace bioaware::runtime
