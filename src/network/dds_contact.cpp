// DdsContact: the topic's WrenchStamped samples, kept by MeasuredContact's reader thread with
// their frame id; the contact message says where they come from.
#include "bioaware/network/dds_contact.hpp"

#include <chrono>

namespace bioaware::network {

DdsContact::DdsContact(const DdsContactOptions& options)
    : MeasuredContact(options.min_force_N, options.sphere_radius_m, options.sphere_centre_m,
                      "no data on " + options.topic + " yet"),
      opt_(options) {
  ddsTopicName(opt_.topic, "topic");
  checkDomain(opt_.domain, "domain");
  pp_ = std::make_unique<Participant>(opt_.domain);
  reader_ = std::make_unique<Reader<WrenchStampedMsg>>(*pp_, opt_.topic);
}

DdsContact::~DdsContact() { stopThread(); }

void DdsContact::readSome() {
  reader_->take(
      [this](const WrenchStampedMsg& m, const dds_sample_info_t&) {
        Eigen::Matrix<double, 6, 1> w;
        w << m.wrench.force.x, m.wrench.force.y, m.wrench.force.z, m.wrench.torque.x, m.wrench.torque.y,
            m.wrench.torque.z;
        keep(w, [&] {
          // The frame changes rarely: only then does the string allocate (off the loop's thread).
          if (m.header.frame_id && frame_id_ != m.header.frame_id) frame_id_ = m.header.frame_id;
        });
      },
      std::chrono::milliseconds(100));
}

void DdsContact::annotate(Json& out) const {
  out["source"] = "dds";
  out["topic"] = opt_.topic;
  out["frame_id"] = frame_id_;
  out["publishers"] = reader_->matchedWriters();
}

Json DdsContact::describe() const {
  return Json{{"name", "F/T sensor on DDS"}, {"kind", "ft"}, {"simulated", false},
              {"link", "DDS domain " + std::to_string(opt_.domain) + " " + opt_.topic},
              {"controller", "contact detection (6.14)-(6.16)"}};
}

}  // namespace bioaware::network
