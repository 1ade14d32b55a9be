// The simulated camera's frame clock and latency queue.
#include "bioaware/softness/delayed_camera.hpp"

namespace bioaware::softness {

bool DelayedCamera::exposureDue(double t_s) {
  if (t_s + 1e-12 < next_frame_t_s_) return false;
  next_frame_t_s_ += period_s_;
  return true;
}

void DelayedCamera::expose(double t_s, double area_m2) {
  if (count_ >= int(pending_.size())) return;
  pending_[(head_ + count_) % pending_.size()] = {t_s, t_s + latency_s_, area_m2};
  ++count_;
}

bool DelayedCamera::deliver(double t_s, double& area_m2, double& capture_t_s) {
  if (count_ == 0 || pending_[head_].deliver_t_s > t_s + 1e-12) return false;
  area_m2 = pending_[head_].area_m2;
  capture_t_s = pending_[head_].capture_t_s;
  head_ = (head_ + 1) % int(pending_.size());
  --count_;
  return true;
}

}  // namespace bioaware::softness
