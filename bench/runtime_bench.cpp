// runtime/loop_1khz: the device loop's thread for 10 s at 1 kHz on the simulated FYD-2, as the
// dashboard runs it (SCHED_FIFO when permitted, absolute deadlines), against the same loop on
// an ordinary thread; runtime/loop_1khz_spin: the same real-time thread spinning the last
// 0.8 ms before each deadline, against it sleeping. The time per operation is the p99.9 period.
#include <cstdlib>
#include <chrono>
#include <memory>
#include <thread>

#include "bioaware/runtime/device_loop.hpp"
#include "bioaware/softness/fyd2_model.hpp"
#include "paired.hpp"

#ifndef BIOAWARE_SOURCE_DIR
#define BIOAWARE_SOURCE_DIR "."
#endif

namespace bioaware::bench {
namespace {

constexpr double kSeconds = 10.0;

/// Runs the loop for kSeconds; reports its p99.9 period as the iteration's (manual) time and
/// keeps the whole summary in `out`.
void runLoop(benchmark::State& state, bool realtime, double spin_s, std::shared_ptr<Json> out) {
  static const softness::Fyd2Model model =
      softness::loadFyd2Model(std::string(BIOAWARE_SOURCE_DIR) + "/models/softness/fyd2.yaml");
  for (auto _ : state) {
    runtime::LoopOptions o;
    o.rate_hz = 1000.0;
    o.realtime.enabled = realtime;
    o.realtime.lock_memory = false;  // process-wide: the bench's other entries would be locked too
    o.realtime.spin_s = spin_s;
    double load[1] = {-1.0};
    getloadavg(load, 1);
    runtime::DeviceLoop loop(model, o);
    loop.startThread();
    std::this_thread::sleep_for(std::chrono::duration<double>(kSeconds));
    loop.stopThread();
    const rt::PeriodStats::Summary s = loop.periodStats();
    *out = s.toJson();
    (*out)["realtime"] = loop.realtimeReport().toJson();
    (*out)["load_avg_1min"] = load[0];  // the machine's load as the run began
    state.SetIterationTime(s.p999_s);
  }
}

}  // namespace

void registerRuntime() {
  auto ours = std::make_shared<Json>(), peer = std::make_shared<Json>();
  PairedBenchmark p{"runtime/loop_1khz", "the same loop on an ordinary thread (no SCHED_FIFO, no prefault)",
                    [ours](benchmark::State& s) { runLoop(s, true, 0.0, ours); },
                    [peer](benchmark::State& s) { runLoop(s, false, 0.0, peer); }, nullptr,
                    [ours, peer](double, double) { return Json{{"seconds", kSeconds}, {"ours", *ours}, {"peer_loop", *peer}}; }};
  p.manual_time = true;
  add(p);
  // The setting for a core given to the loop: 80 % of each period busy-waited, within the
  // kernel's 95 % RT budget, so the thread never sleeps through a deadline's wake-up.
  auto spin = std::make_shared<Json>(), sleep = std::make_shared<Json>();
  PairedBenchmark q{"runtime/loop_1khz_spin", "the same real-time loop sleeping to each deadline (spin_s = 0)",
                    [spin](benchmark::State& s) { runLoop(s, true, 0.8e-3, spin); },
                    [sleep](benchmark::State& s) { runLoop(s, true, 0.0, sleep); }, nullptr,
                    [spin, sleep](double, double) { return Json{{"seconds", kSeconds}, {"ours", *spin}, {"peer_loop", *sleep}}; }};
  q.manual_time = true;
  add(q);
}

}  // namespace bioaware::bench
