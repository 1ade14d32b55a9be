// The real-time loop's pieces (realtime.hpp): the histogram's percentiles against exact order
// statistics, absolute deadlines and skipped overruns, the thread set-up and its report.
#include "bioaware/core/realtime.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <random>
#include <thread>
#include <vector>

#include "alloc_count.hpp"

using namespace bioaware::rt;

TEST(PeriodStats, BinsCoverEveryPeriodFromAbove) {
  for (std::int64_t ns : {0LL, 999LL, 1000LL, 999999LL, 4999999LL, 5000000LL, 5099999LL, 5100000LL, 999999999LL, 5000000000LL}) {
    const int b = PeriodStats::binOf(ns);
    ASSERT_GE(b, 0);
    ASSERT_LT(b, PeriodStats::kBins);
    if (ns < 1000000000) {
      EXPECT_GT(PeriodStats::binUpper_s(b), ns * 1e-9) << ns;
      if (b > 0) { EXPECT_LE(PeriodStats::binUpper_s(b - 1), ns * 1e-9 + 1e-15) << ns; }
    } else {
      EXPECT_EQ(b, PeriodStats::kBins - 1);
    }
  }
}

TEST(PeriodStats, PercentilesMatchTheSortedPeriods) {
  // A 1 kHz loop's periods: jitter around 1 ms, a tail of late ticks, a few stalls.
  std::mt19937 rng(3);
  std::normal_distribution<double> jitter(1e-3, 20e-6);
  std::exponential_distribution<double> tail(1.0 / 400e-6);
  std::vector<std::int64_t> periods;
  PeriodStats stats(1000000);
  for (int i = 0; i < 200000; ++i) {
    double p = jitter(rng);
    if (i % 97 == 0) p += tail(rng);
    if (i % 20011 == 0) p = 0.012 + 1e-4 * i / 20011;  // stalls of 12 ms
    const auto ns = static_cast<std::int64_t>(std::max(p, 0.0) * 1e9);
    periods.push_back(ns);
    stats.record(ns);
  }
  stats.addMissed(7);
  stats.setSpan(0, 200 * 1000000000LL);
  const PeriodStats::Summary s = stats.summary();
  std::vector<std::int64_t> sorted = periods;
  std::sort(sorted.begin(), sorted.end());
  const auto exact = [&](double q) { return sorted[static_cast<std::size_t>(std::ceil(q * sorted.size())) - 1] * 1e-9; };
  EXPECT_EQ(s.periods, periods.size());
  for (const auto& [q, got] : {std::pair{0.5, s.p50_s}, std::pair{0.99, s.p99_s}, std::pair{0.999, s.p999_s}}) {
    const double truth = exact(q);
    const double width = truth < 5e-3 ? 1e-6 : 1e-4;
    EXPECT_GE(got, truth) << q;
    EXPECT_LE(got, truth + width) << q;
  }
  EXPECT_DOUBLE_EQ(s.worst_s, sorted.back() * 1e-9);
  double sum = 0;
  for (auto p : periods) sum += p * 1e-9;
  EXPECT_NEAR(s.mean_s, sum / periods.size(), 1e-12);
  EXPECT_EQ(s.missed_deadlines, 7u);
  EXPECT_NEAR(s.rate_hz, 1000.0, 1e-9);
  const bioaware::Json j = s.toJson();
  for (const char* key : {"rate_hz", "period_p50_s", "period_p99_s", "period_p999_s", "period_worst_s", "missed_deadlines"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  stats.reset();
  EXPECT_EQ(stats.summary().periods, 0u);
}

TEST(PeriodStats, RecordingAllocatesNothing) {
  BIOAWARE_REQUIRE_ALLOC_COUNT();
  PeriodStats stats(1000000);
  EXPECT_EQ(bioaware::test::countAllocations([&] {
              for (int i = 0; i < 1000; ++i) stats.record(1000000 + i);
            }),
            0);
}

TEST(PeriodicClock, DeadlinesAreAbsoluteAndOverrunsSkipped) {
  PeriodicClock clock(1000000);  // 1 ms
  clock.start();
  const std::int64_t t0 = PeriodicClock::now_ns();
  std::uint64_t missed = 0;
  std::int64_t last = 0;
  for (int k = 1; k <= 5; ++k) {
    last = clock.waitNext(missed);
    // Never before its deadline, however loaded the machine (TIMER_ABSTIME).
    EXPECT_GE(last, t0 + (k - 1) * 1000000);
  }
  // 5.5 periods of work without sleeping: at least five deadlines have passed.
  while (PeriodicClock::now_ns() < last + 5500000) {
  }
  const std::int64_t woke = clock.waitNext(missed);
  EXPECT_GE(missed, 5u);
  EXPECT_GE(woke, last + 5500000);
}

TEST(PeriodStats, LatenciesAreTheirOwnDistribution) {
  // Latencies (wake-up minus deadline) against their sorted values, apart from the periods.
  std::mt19937 rng(5);
  std::exponential_distribution<double> late(1.0 / 30e-6);
  PeriodStats stats(1000000);
  std::vector<std::int64_t> lat;
  for (int i = 0; i < 50000; ++i) {
    auto ns = static_cast<std::int64_t>(late(rng) * 1e9);
    if (i % 4999 == 0) ns = 1800000 + i;  // the VM's rare 1.8 ms wake-ups
    lat.push_back(ns);
    stats.recordLatency(ns);
  }
  stats.recordLatency(-40);  // a clock read before the deadline counts as 0, never negative
  lat.push_back(0);
  const PeriodStats::Summary s = stats.summary();
  std::sort(lat.begin(), lat.end());
  const auto exact = [&](double q) { return lat[static_cast<std::size_t>(std::ceil(q * lat.size())) - 1] * 1e-9; };
  EXPECT_EQ(s.wakeups, lat.size());
  EXPECT_EQ(s.periods, 0u);  // nothing recorded as a period
  for (const auto& [q, got] : {std::pair{0.5, s.latency_p50_s}, std::pair{0.99, s.latency_p99_s}, std::pair{0.999, s.latency_p999_s}}) {
    EXPECT_GE(got, exact(q)) << q;
    EXPECT_LE(got, exact(q) + 1e-6) << q;
  }
  EXPECT_DOUBLE_EQ(s.latency_worst_s, lat.back() * 1e-9);
  const bioaware::Json j = s.toJson();
  for (const char* key : {"wakeups", "latency_p50_s", "latency_p99_s", "latency_p999_s", "latency_worst_s"}) EXPECT_TRUE(j.contains(key)) << key;
  stats.reset();
  EXPECT_EQ(stats.summary().wakeups, 0u);
  EXPECT_EQ(stats.summary().latency_worst_s, 0.0);
}

TEST(PeriodicClock, ASpinningWaitNeverReturnsBeforeItsDeadline) {
  // Half of each 2 ms period spun: the wake-up is at or after the deadline, every time, and
  // deadline_ns() is the one just waited for (absolute: start + (k + deadlines skipped so far)
  // periods, so also on a loaded machine that makes the clock skip some).
  PeriodicClock clock(2000000, 1000000);
  clock.start();
  const std::int64_t d0 = clock.deadline_ns();
  std::uint64_t missed = 0, skipped = 0;
  for (int k = 1; k <= 20; ++k) {
    const std::int64_t woke = clock.waitNext(missed);
    skipped += missed;
    EXPECT_GE(woke, clock.deadline_ns());
    EXPECT_EQ(clock.deadline_ns(), d0 + (k + static_cast<std::int64_t>(skipped)) * 2000000LL);
  }
  // A spin of a whole period or more is cut to just under it: the clock still sleeps once.
  PeriodicClock whole(1000000, 5000000);
  whole.start();
  EXPECT_GE(whole.waitNext(missed), whole.deadline_ns());
}

TEST(Realtime, TheThreadGetsWhatIsPermittedAndSaysWhy) {
  RealtimeReport report;
  int policy = -1;
  std::thread t([&] {
    RealtimeOptions o;
    o.lock_memory = false;  // process-wide: not in a test binary
    report = enterRealtime(o);
    sched_param sp{};
    pthread_getschedparam(pthread_self(), &policy, &sp);
  });
  t.join();
  EXPECT_TRUE(report.requested);
  if (report.fifo) {
    EXPECT_EQ(policy, SCHED_FIFO);
    EXPECT_EQ(report.priority, 80);
    EXPECT_TRUE(report.fifo_error.empty());
  } else {
    EXPECT_NE(policy, SCHED_FIFO);
    EXPECT_NE(report.fifo_error.find("SCHED_FIFO"), std::string::npos);  // the refusal, with errno's text
  }
  EXPECT_FALSE(report.memory_locked);
  EXPECT_GE(report.stack_prefaulted_bytes, 256u * 1024u);
  EXPECT_EQ(report.toJson()["sched_fifo"], report.fifo);
  EXPECT_EQ(report.toJson()["spin_s"], 0.0);

  RealtimeOptions off;
  off.enabled = false;
  const RealtimeReport none = enterRealtime(off);
  EXPECT_FALSE(none.requested || none.fifo || none.memory_locked);
}
