// DdsFtSource: the topic's WrenchStamped samples as F/T samples, with their frame id.
#include "bioaware/network/dds_ft_source.hpp"

#include <chrono>

#include "bioaware/network/messages.hpp"

namespace bioaware::network {

DdsFtSource::DdsFtSource(const DdsFtOptions& options)
    : options_(options), patch_(runtime::spherePatch(options.sphere_radius_m, options.sphere_centre_m)) {
  ddsTopicName(options_.topic, "topic");
  checkDomain(options_.domain, "domain");
  info_.name = "F/T sensor on DDS";
  info_.source = "dds";
  info_.simulated = false;
  info_.link = "DDS domain " + std::to_string(options_.domain) + " " + options_.topic;
  info_.no_data = "no data on " + options_.topic + " yet";
  pp_ = std::make_unique<Participant>(options_.domain);
  reader_ = std::make_unique<Reader<WrenchStampedMsg>>(*pp_, options_.topic);
}

runtime::FtRead DdsFtSource::next(runtime::FtSample& out) {
  if (pending_at_ < pending_n_) {
    out = pending_[pending_at_++];
    return runtime::FtRead::Ok;
  }
  pending_n_ = pending_at_ = 0;
  reader_->take(
      [this](const WrenchStampedMsg& m, const dds_sample_info_t&) {
        if (pending_n_ >= int(std::size(pending_))) return;  // more than a batch between two reads: the oldest kept
        runtime::FtSample& s = pending_[pending_n_++];
        s.wrench << m.wrench.force.x, m.wrench.force.y, m.wrench.force.z, m.wrench.torque.x, m.wrench.torque.y,
            m.wrench.torque.z;
        s.stamp_s = seconds(m.header.stamp);
        s.sequence = sequence_++;
        s.status = 0;
        s.has_truth = false;
        // The frame changes rarely: only then does the string allocate (off the loop's thread).
        std::lock_guard<std::mutex> lock(mutex_);
        if (m.header.frame_id && frame_id_ != m.header.frame_id) frame_id_ = m.header.frame_id;
      },
      std::chrono::milliseconds(100));
  if (pending_n_ == 0) return runtime::FtRead::Timeout;
  out = pending_[pending_at_++];
  return runtime::FtRead::Ok;
}

Json DdsFtSource::annotations() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return Json{{"topic", options_.topic}, {"frame_id", frame_id_}, {"publishers", reader_->matchedWriters()}};
}

std::unique_ptr<runtime::FtSource> ddsFtSource(const runtime::SessionConfig& c) {
  if (c.ft_sensor != "dds") return nullptr;
  DdsFtOptions d;
  d.topic = c.dds_topic;
  d.domain = c.dds_domain;
  return std::make_unique<DdsFtSource>(d);
}

}  // namespace bioaware::network
