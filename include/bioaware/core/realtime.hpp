// A real-time periodic loop's pieces: the thread's set-up (SCHED_FIFO when permitted, mlockall,
// prefaulted stack), absolute-deadline sleeping, and lock-free period statistics.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <ctime>
#include <string>

#include "bioaware/core/json.hpp"

namespace bioaware::rt {

struct RealtimeOptions {
  bool enabled = true;          ///< false: an ordinary thread (no FIFO, no lock, no prefault)
  int fifo_priority = 80;       ///< SCHED_FIFO priority (1–99); above the kernel's threaded IRQs (50)
  bool lock_memory = true;      ///< mlockall(MCL_CURRENT | MCL_FUTURE): no page fault on the tick
  std::size_t stack_prefault_bytes = 256 * 1024;  ///< stack touched once before the first tick
};

/// What the calling thread got; every refusal says why (errno's text).
struct RealtimeReport {
  bool requested = false;
  bool fifo = false;  ///< SCHED_FIFO granted
  int priority = 0;
  std::string fifo_error;  ///< empty when granted
  bool memory_locked = false;
  std::string lock_error;
  std::size_t stack_prefaulted_bytes = 0;
  Json toJson() const;
};

/// Call on the loop's own thread before its first tick. Never throws: what cannot be had is
/// reported. mlockall is process-wide (it also locks the other threads' pages).
RealtimeReport enterRealtime(const RealtimeOptions& options);

/// Absolute deadlines on CLOCK_MONOTONIC: deadline k = start + k · period, slept to with
/// clock_nanosleep(TIMER_ABSTIME), so the loop's rate does not drift with the work's duration.
class PeriodicClock {
 public:
  explicit PeriodicClock(std::int64_t period_ns);
  std::int64_t period_ns() const { return period_ns_; }
  /// Sets deadline 0 to now.
  void start();
  /// Sleeps until the next deadline; returns the wake-up time (ns, CLOCK_MONOTONIC). When the
  /// loop is already past it (an overrun), the deadlines it missed are skipped rather than
  /// run in a burst: `missed` gets their count (0 normally).
  std::int64_t waitNext(std::uint64_t& missed);
  static std::int64_t now_ns();

 private:
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
};

/// Distribution of the loop's periods (wake-up to wake-up). One writer (the loop thread), any
/// number of readers: every field is an atomic updated with relaxed stores, so no reader can
/// block the loop (no lock anywhere). Fixed size, allocated with its owner.
class PeriodStats {
 public:
  /// Bins: 1 µs wide below 5 ms, 100 µs wide from 5 ms to 1 s, then one overflow bin.
  static constexpr int kFineBins = 5000;
  static constexpr int kCoarseBins = 9950;
  static constexpr int kBins = kFineBins + kCoarseBins + 1;

  explicit PeriodStats(std::int64_t nominal_period_ns);
  void reset();
  /// The loop thread: one period (wake-up to wake-up).
  void record(std::int64_t period_ns);
  void addMissed(std::uint64_t n) { missed_.fetch_add(n, std::memory_order_relaxed); }
  /// The loop thread: the wall time the recorded ticks span (for the rate).
  void setSpan(std::int64_t first_wake_ns, std::int64_t last_wake_ns);

  struct Summary {
    std::uint64_t periods = 0;
    double rate_hz = 0, mean_s = 0, p50_s = 0, p99_s = 0, p999_s = 0, worst_s = 0, nominal_s = 0;
    std::uint64_t missed_deadlines = 0;
    Json toJson() const;  ///< {rate_hz, period_p50_s, period_p99_s, period_p999_s, ...}
  };
  /// Any thread. Percentiles are bin upper edges (1 µs resolution below 5 ms), never below the
  /// true value; worst is exact.
  Summary summary() const;

  static int binOf(std::int64_t period_ns);
  static double binUpper_s(int bin);

 private:
  std::int64_t nominal_ns_;
  std::array<std::atomic<std::uint32_t>, kBins> bins_{};
  std::atomic<std::uint64_t> count_{0}, missed_{0};
  std::atomic<std::int64_t> sum_ns_{0}, worst_ns_{0}, first_ns_{0}, last_ns_{0};
};

}  // namespace bioaware::rt
