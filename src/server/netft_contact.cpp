// NetFtContact: the Net F/T's records, kept by MeasuredContact's reader thread, with the RDT
// sequence and status word of the latest one.
#include "bioaware/server/netft_contact.hpp"

#include "bioaware/core/error.hpp"

namespace bioaware::server {

NetFtContact::NetFtContact(const NetFtContactOptions& options)
    : MeasuredContact(options.min_force_N, options.sphere_radius_m, options.sphere_centre_m, "no data from the Net F/T yet"),
      opt_(options) {
  try {
    stream_ = std::make_unique<devices::NetFtStream>(opt_.netft, opt_.bias);
  } catch (const InputError& e) {
    throw InputError("netft.host", e.what());
  }
}

NetFtContact::~NetFtContact() { stopThread(); }

void NetFtContact::starting() { stream_->start(); }

void NetFtContact::readSome() {
  devices::NetFtSample s;
  if (stream_->read(s) != devices::ReadStatus::Ok) return;  // at most netft.timeout_s
  keep(s.wrench, [&] {
    status_word_ = s.status;
    ft_sequence_ = s.ft_sequence;
  });
}

void NetFtContact::annotate(Json& out) const {
  out["source"] = "netft";
  out["ft_sequence"] = ft_sequence_;
  out["sensor_status"] = status_word_;
}

Json NetFtContact::describe() const {
  return Json{{"name", "ATI Net F/T"}, {"kind", "ft"}, {"simulated", false},
              {"link", opt_.netft.host + ":" + std::to_string(opt_.netft.port)},
              {"controller", "contact detection (6.14)-(6.16)"}};
}

}  // namespace bioaware::server
