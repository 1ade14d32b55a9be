// A session's qb device: open, ping, info, kind, each failure an InputError naming the block.
#include "bioaware/runtime/qb_link.hpp"

#include "bioaware/core/error.hpp"

namespace bioaware::runtime {

std::string openQbDevice(devices::QbDevice& device, const QbLinkConfig& link, const std::string& block, const char* kind) {
  devices::QbSerialConfig c;
  c.port = link.port;
  c.baud = link.baud;
  c.id = link.id;
  c.reply_timeout = std::chrono::milliseconds(link.reply_timeout_ms);
  c.attempts = link.attempts;
  const std::string where = showValue(link.port);
  const devices::QbStatus opened = device.open(c);
  if (opened == devices::QbStatus::InvalidArgument) throw InputError(block + ".id", "must be 1..255, got " + showValue(link.id));
  if (opened != devices::QbStatus::Ok) throw InputError(block + ".port", "cannot open " + where + ": " + device.lastError());
  const devices::QbStatus ping = device.ping();
  if (ping != devices::QbStatus::Ok)
    throw InputError(block + ".port", "no device answers id " + std::to_string(link.id) + " on " + where + " (" + toString(ping) +
                                          " after " + std::to_string(link.attempts) + " x " + std::to_string(link.reply_timeout_ms) + " ms)");
  std::string info;
  if (device.getInfo(info) != devices::QbStatus::Ok) info.clear();
  const std::string found = devices::qbKindFromInfo(info);
  if (found != kind)
    throw InputError(block, "the device with id " + std::to_string(link.id) + " on " + where + " is a " + found + ", not a " + kind);
  return info;
}

}  // namespace bioaware::runtime
