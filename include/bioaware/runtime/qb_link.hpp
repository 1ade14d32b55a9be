// Opening a qbrobotics device for a session (the config's qbmove: and softhand: blocks): the
// port, its id and timeouts, and the checks that say clearly when nothing answers there.
#pragma once

#include <string>

#include "bioaware/devices/qb_device.hpp"

namespace bioaware::runtime {

struct QbLinkConfig {
  std::string port;          ///< `port`: e.g. /dev/ttyUSB0
  int baud = 460800;         ///< `baud`
  int id = 1;                ///< `id`, 1..255
  int reply_timeout_ms = 50; ///< `reply_timeout_ms`, 1..1000
  int attempts = 3;          ///< `attempts`, 1..5
};

/// Opens `device` on `link`, pings it and reads its info text; the device must be of `kind`
/// ("qbmove" | "softhand", by qbKindFromInfo). Throws InputError naming `block` + ".port" (the
/// port cannot be opened, nothing answers the id) or `block` (another kind answers). Returns
/// the info text.
std::string openQbDevice(devices::QbDevice& device, const QbLinkConfig& link, const std::string& block, const char* kind);

}  // namespace bioaware::runtime
