// The real-time loop's pieces (realtime.hpp): SCHED_FIFO, mlockall, the prefaulted stack,
// clock_nanosleep to absolute deadlines (with an optional spin), and the lock-free histograms.
#include "bioaware/core/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace bioaware::rt {
namespace {

/// Touches `bytes` of this thread's stack below the caller's frame, so that the pages the
/// loop will use are mapped (and locked) before the first tick rather than faulted in on it.
[[gnu::noinline]] std::size_t prefaultStack(std::size_t bytes) {
  constexpr std::size_t kChunk = 4096;
  unsigned char buffer[kChunk];
  for (std::size_t i = 0; i < kChunk; i += 64) buffer[i] = 0;
  asm volatile("" : : "r"(buffer) : "memory");  // the writes above must happen
  return bytes > kChunk ? kChunk + prefaultStack(bytes - kChunk) : kChunk;
}

}  // namespace

Json RealtimeReport::toJson() const {
  Json j{{"requested", requested}, {"sched_fifo", fifo}, {"priority", priority},
         {"memory_locked", memory_locked}, {"stack_prefaulted_bytes", stack_prefaulted_bytes}, {"spin_s", spin_s}};
  if (!fifo_error.empty()) j["sched_fifo_error"] = fifo_error;
  if (!lock_error.empty()) j["memory_lock_error"] = lock_error;
  return j;
}

RealtimeReport enterRealtime(const RealtimeOptions& o) {
  RealtimeReport r;
  r.requested = o.enabled;
  r.spin_s = o.spin_s;
  if (!o.enabled) return r;
  sched_param sp{};
  sp.sched_priority = std::clamp(o.fifo_priority, sched_get_priority_min(SCHED_FIFO), sched_get_priority_max(SCHED_FIFO));
  if (const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp); err == 0) {
    r.fifo = true;
    r.priority = sp.sched_priority;
  } else {
    r.fifo_error = std::string("pthread_setschedparam(SCHED_FIFO, ") + std::to_string(sp.sched_priority) + "): " + std::strerror(err);
  }
  if (o.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      r.memory_locked = true;
    } else {
      r.lock_error = std::string("mlockall: ") + std::strerror(errno);
    }
  }
  if (o.stack_prefault_bytes > 0) r.stack_prefaulted_bytes = prefaultStack(o.stack_prefault_bytes);
  return r;
}

PeriodicClock::PeriodicClock(std::int64_t period_ns, std::int64_t spin_ns)
    : period_ns_(std::max<std::int64_t>(period_ns, 1)), spin_ns_(std::clamp<std::int64_t>(spin_ns, 0, period_ns_ - 1)) {}

std::int64_t PeriodicClock::now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

void PeriodicClock::start() { next_ns_ = now_ns(); }

std::int64_t PeriodicClock::waitNext(std::uint64_t& missed) {
  next_ns_ += period_ns_;
  missed = 0;
  std::int64_t now = now_ns();
  if (now > next_ns_) {
    // Overrun: the deadlines already past are lost; the next one is the first still ahead.
    const std::int64_t behind = (now - next_ns_) / period_ns_ + 1;
    missed = static_cast<std::uint64_t>(behind);
    next_ns_ += behind * period_ns_;
  }
  const std::int64_t wake = next_ns_ - spin_ns_;
  if (now < wake) {
    const timespec ts{static_cast<time_t>(wake / 1000000000), static_cast<long>(wake % 1000000000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }
  now = now_ns();
  // The spin: the vCPU stays running through the deadline, so no halt-to-run wake-up delay
  // falls on the tick (RealtimeOptions::spin_s).
  while (now < next_ns_) now = now_ns();
  return now;
}

void DurationHistogram::reset() {
  for (auto& b : bins_) b.store(0, std::memory_order_relaxed);
  count_.store(0, std::memory_order_relaxed);
  sum_ns_.store(0, std::memory_order_relaxed);
  worst_ns_.store(0, std::memory_order_relaxed);
}

int DurationHistogram::binOf(std::int64_t ns) {
  const std::int64_t us = std::max<std::int64_t>(ns, 0) / 1000;
  if (us < kFineBins) return static_cast<int>(us);
  const std::int64_t coarse = (us - kFineBins) / 100;
  return coarse < kCoarseBins ? kFineBins + static_cast<int>(coarse) : kBins - 1;
}

double DurationHistogram::binUpper_s(int bin) {
  if (bin < kFineBins) return (bin + 1) * 1e-6;
  if (bin < kBins - 1) return (kFineBins + (bin - kFineBins + 1) * 100) * 1e-6;
  return 1.0;  // the overflow bin: at least a second (worst gives the value)
}

void DurationHistogram::record(std::int64_t ns) {
  // One writer: load + store is enough (no read-modify-write needed for the bin count).
  auto& b = bins_[static_cast<std::size_t>(binOf(ns))];
  b.store(b.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  sum_ns_.store(sum_ns_.load(std::memory_order_relaxed) + ns, std::memory_order_relaxed);
  if (ns > worst_ns_.load(std::memory_order_relaxed)) worst_ns_.store(ns, std::memory_order_relaxed);
  count_.store(count_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
}

std::uint64_t DurationHistogram::population() const {
  std::uint64_t n = 0;
  for (const auto& b : bins_) n += b.load(std::memory_order_relaxed);
  return n;
}

double DurationHistogram::percentile_s(double p, std::uint64_t n) const {
  if (n == 0) return 0.0;
  const double worst_s = worst_ns() * 1e-9;
  const auto need = std::max<std::uint64_t>(static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(n))), 1);
  std::uint64_t cum = 0;
  for (int i = 0; i < kBins; ++i) {
    cum += bins_[static_cast<std::size_t>(i)].load(std::memory_order_relaxed);
    if (cum >= need) return std::min(binUpper_s(i), std::max(worst_s, 1e-9));
  }
  return worst_s;
}

PeriodStats::PeriodStats(std::int64_t nominal_period_ns) : nominal_ns_(nominal_period_ns) {}

void PeriodStats::reset() {
  periods_.reset();
  latencies_.reset();
  missed_.store(0, std::memory_order_relaxed);
  first_ns_.store(0, std::memory_order_relaxed);
  last_ns_.store(0, std::memory_order_relaxed);
}

void PeriodStats::setSpan(std::int64_t first_wake_ns, std::int64_t last_wake_ns) {
  first_ns_.store(first_wake_ns, std::memory_order_relaxed);
  last_ns_.store(last_wake_ns, std::memory_order_relaxed);
}

PeriodStats::Summary PeriodStats::summary() const {
  Summary s;
  s.nominal_s = nominal_ns_ * 1e-9;
  s.missed_deadlines = missed_.load(std::memory_order_relaxed);
  s.worst_s = periods_.worst_ns() * 1e-9;
  s.latency_worst_s = latencies_.worst_ns() * 1e-9;
  const std::uint64_t w = latencies_.population();
  s.wakeups = w;
  s.latency_p50_s = latencies_.percentile_s(0.5, w);
  s.latency_p99_s = latencies_.percentile_s(0.99, w);
  s.latency_p999_s = latencies_.percentile_s(0.999, w);
  const std::uint64_t n = periods_.population();
  s.periods = n;
  if (n == 0) return s;
  const std::uint64_t count = periods_.count();
  s.mean_s = periods_.sum_ns() * 1e-9 / static_cast<double>(count);
  const std::int64_t span = last_ns_.load(std::memory_order_relaxed) - first_ns_.load(std::memory_order_relaxed);
  s.rate_hz = span > 0 ? static_cast<double>(count) / (span * 1e-9) : 0.0;
  s.p50_s = periods_.percentile_s(0.5, n);
  s.p99_s = periods_.percentile_s(0.99, n);
  s.p999_s = periods_.percentile_s(0.999, n);
  return s;
}

Json PeriodStats::Summary::toJson() const {
  return {{"rate_hz", rate_hz},
          {"periods", periods},
          {"period_nominal_s", nominal_s},
          {"period_mean_s", mean_s},
          {"period_p50_s", p50_s},
          {"period_p99_s", p99_s},
          {"period_p999_s", p999_s},
          {"period_worst_s", worst_s},
          {"missed_deadlines", missed_deadlines},
          {"wakeups", wakeups},
          {"latency_p50_s", latency_p50_s},
          {"latency_p99_s", latency_p99_s},
          {"latency_p999_s", latency_p999_s},
          {"latency_worst_s", latency_worst_s}};
}

}  // namespace bioaware::rt
