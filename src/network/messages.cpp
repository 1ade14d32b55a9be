// Filling the generated C structs: strings and sequences point into storage the message object
// owns (_release false, so DDS never frees them); a fill only writes numbers.
#include "bioaware/network/messages.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include "bioaware/core/error.hpp"
#include "bioaware/runtime/ft_source.hpp"

namespace bioaware::network {
namespace {

char* text(std::string& s) { return s.data(); }  // DDS only reads it when writing

void setHeader(HeaderMsg& h, std::string& frame, double stamp) {
  h.stamp = rosTime(stamp);
  h.frame_id = text(frame);
}

template <class Seq, class T>
void point(Seq& seq, std::vector<T>& storage) {
  seq._maximum = seq._length = std::uint32_t(storage.size());
  seq._buffer = storage.empty() ? nullptr : storage.data();
  seq._release = false;
}

}  // namespace

TimeMsg rosTime(double t) noexcept {
  TimeMsg m{};
  if (!std::isfinite(t)) return m;
  double sec = std::floor(t);
  long long ns = std::llround((t - sec) * 1e9);
  if (ns >= 1000000000LL) {  // rounding up to the next second
    sec += 1.0;
    ns -= 1000000000LL;
  }
  m.sec = std::int32_t(sec);
  m.nanosec = std::uint32_t(ns);
  return m;
}

double seconds(const TimeMsg& t) noexcept { return double(t.sec) + 1e-9 * double(t.nanosec); }

double wallClock() noexcept { return runtime::systemClock_s(); }  // the F/T samples' clock too

WrenchMessage::WrenchMessage(std::string frame_id) : frame_(std::move(frame_id)) { setHeader(msg_.header, frame_, 0.0); }

const WrenchStampedMsg& WrenchMessage::fill(double stamp, const Eigen::Matrix<double, 6, 1>& w) noexcept {
  setHeader(msg_.header, frame_, stamp);
  msg_.wrench.force = {w[0], w[1], w[2]};
  msg_.wrench.torque = {w[3], w[4], w[5]};
  return msg_;
}

PointMessage::PointMessage(std::string frame_id) : frame_(std::move(frame_id)) { setHeader(msg_.header, frame_, 0.0); }

const PointStampedMsg& PointMessage::fill(double stamp, const Eigen::Vector3d& p) noexcept {
  setHeader(msg_.header, frame_, stamp);
  msg_.point = {p.x(), p.y(), p.z()};
  return msg_;
}

JointStateMessage::JointStateMessage(std::string frame_id, std::vector<std::string> joints)
    : frame_(std::move(frame_id)), names_(std::move(joints)), position_(names_.size(), 0.0), effort_(names_.size(), 0.0) {
  if (names_.empty()) throw InputError("joints", "a JointState needs at least one joint");
  for (auto& n : names_) name_ptrs_.push_back(text(n));
  setHeader(msg_.header, frame_, 0.0);
  point(msg_.name, name_ptrs_);
  point(msg_.position, position_);
  msg_.velocity = {0, 0, nullptr, false};
  point(msg_.effort, effort_);
}

const JointStateMsg& JointStateMessage::fill(double stamp, const double* position, const double* effort) noexcept {
  setHeader(msg_.header, frame_, stamp);
  std::memcpy(position_.data(), position, position_.size() * sizeof(double));
  std::memcpy(effort_.data(), effort, effort_.size() * sizeof(double));
  return msg_;
}

LabelledArrayMessage::LabelledArrayMessage(std::vector<std::string> labels)
    : labels_(std::move(labels)), dims_(labels_.size()), data_(labels_.size(), 0.0) {
  if (labels_.empty()) throw InputError("labels", "a labelled array needs at least one label");
  for (std::size_t i = 0; i < labels_.size(); ++i) dims_[i] = {text(labels_[i]), 1u, 1u};
  point(msg_.layout.dim, dims_);
  msg_.layout.data_offset = 0;
  point(msg_.data, data_);
}

const Float64MultiArrayMsg& LabelledArrayMessage::fill(const double* values) noexcept {
  std::memcpy(data_.data(), values, data_.size() * sizeof(double));
  return msg_;
}

StringMsg stringMessage(const std::string& s) noexcept {
  StringMsg m;
  m.data = const_cast<char*>(s.c_str());  // DDS only reads it when writing
  return m;
}

double labelled(const Float64MultiArrayMsg& m, const char* label) noexcept {
  for (std::uint32_t i = 0; i < m.layout.dim._length; ++i)
    if (m.layout.dim._buffer[i].label && std::strcmp(m.layout.dim._buffer[i].label, label) == 0 &&
        std::uint64_t(m.layout.data_offset) + i < m.data._length)
      return m.data._buffer[m.layout.data_offset + i];
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace bioaware::network
