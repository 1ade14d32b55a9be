// DdsContact: the latest WrenchStamped of the topic, kept by a reader thread, and the contact
// detected on it (server::measuredContactJson, as for a Net F/T) on the server's thread.
#include "bioaware/network/dds_contact.hpp"

#include <chrono>

#include "bioaware/core/error.hpp"
#include "bioaware/server/netft_contact.hpp"

namespace bioaware::network {
namespace {
double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

DdsContact::DdsContact(const DdsContactOptions& options) : opt_(options) {
  ddsTopicName(opt_.topic, "topic");
  checkDomain(opt_.domain, "domain");
  pp_ = std::make_unique<Participant>(opt_.domain);
  reader_ = std::make_unique<Reader<WrenchStampedMsg>>(*pp_, opt_.topic);
}

DdsContact::~DdsContact() { stopThread(); }

void DdsContact::startThread() {
  if (thread_.joinable()) return;
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
}

void DdsContact::stopThread() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void DdsContact::run() {
  while (!stop_.load(std::memory_order_acquire)) {
    reader_->take(
        [this](const WrenchStampedMsg& m, const dds_sample_info_t&) {
          std::lock_guard<std::mutex> lock(mutex_);
          wrench_ << m.wrench.force.x, m.wrench.force.y, m.wrench.force.z, m.wrench.torque.x, m.wrench.torque.y,
              m.wrench.torque.z;
          // The frame changes rarely: only then does the string allocate (off the loop's thread).
          if (m.header.frame_id && frame_id_ != m.header.frame_id) frame_id_ = m.header.frame_id;
          last_t_ = nowSeconds();
          samples_.fetch_add(1, std::memory_order_relaxed);
        },
        std::chrono::milliseconds(100));
  }
}

Json DdsContact::describe() const {
  return Json{{"name", "F/T sensor on DDS"}, {"kind", "ft"}, {"simulated", false},
              {"link", "DDS domain " + std::to_string(opt_.domain) + " " + opt_.topic},
              {"controller", "contact detection (6.14)-(6.16)"}};
}

Json DdsContact::at(double t) {
  Eigen::Matrix<double, 6, 1> w;
  double last;
  std::string frame;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    w = wrench_;
    last = last_t_;
    frame = frame_id_;
  }
  Json out = server::measuredContactJson(t, w, last < 0.0 ? -1.0 : nowSeconds() - last, opt_.min_force_N,
                                         opt_.sphere_radius, opt_.sphere_centre, "no data on " + opt_.topic + " yet");
  out["source"] = "dds";
  out["topic"] = opt_.topic;
  out["frame_id"] = frame;
  out["samples"] = samples();
  out["publishers"] = reader_->matchedWriters();
  return out;
}

}  // namespace bioaware::network
