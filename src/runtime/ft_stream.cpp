// FtStream: the reader thread, the ring and the latest sample.
#include "bioaware/runtime/ft_stream.hpp"

namespace bioaware::runtime {

FtStream::FtStream(FtSource& source, bool ring) : source_(source), ring_(ring ? std::make_unique<Ring>() : nullptr) {}

FtStream::~FtStream() { stopThread(); }

void FtStream::startThread() {
  if (thread_.joinable()) return;
  stop_.store(false);
  source_.start();
  thread_ = std::thread([this] {
    FtSample s;
    while (!stop_.load(std::memory_order_acquire)) {
      if (source_.next(s) != FtRead::Ok) continue;
      if (ring_ && !ring_->push(s)) dropped_.fetch_add(1, std::memory_order_relaxed);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        latest_ = s;
        latest_t_ = std::chrono::steady_clock::now();
      }
      samples_.fetch_add(1, std::memory_order_release);
    }
  });
}

void FtStream::stopThread() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

bool FtStream::latest(FtSample& s, double& age_s) const {
  if (samples() == 0) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  s = latest_;
  age_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - latest_t_).count();
  return true;
}

}  // namespace bioaware::runtime
