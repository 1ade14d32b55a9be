// The process-wide stop flag and its signal handlers: one lock-free atomic, so the handler is
// async-signal-safe and a real-time loop polls it without a lock or a system call.
#include "bioaware/core/stop.hpp"

#include <atomic>
#include <csignal>
#include <thread>

namespace bioaware {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
std::atomic<int> g_listeners{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

extern "C" void onStopSignal(int sig) {
  const bool insists = g_stop.load(std::memory_order_relaxed) && g_signal.load(std::memory_order_relaxed) == sig;
  if (insists || g_listeners.load(std::memory_order_acquire) == 0) {
    // The second signal of a kind (the user insists), or nobody polls the flag: end as the
    // default action would.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_signal.store(sig, std::memory_order_relaxed);
  g_stop.store(true, std::memory_order_release);
}

}  // namespace

void installStopSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // blocking reads resume; loops poll the flag instead
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

StopListener::StopListener() noexcept { g_listeners.fetch_add(1, std::memory_order_acq_rel); }
StopListener::~StopListener() { g_listeners.fetch_sub(1, std::memory_order_acq_rel); }

bool stopRequested() noexcept { return g_stop.load(std::memory_order_acquire); }

void requestStop() noexcept { g_stop.store(true, std::memory_order_release); }

void clearStopRequest() noexcept {
  g_signal.store(0, std::memory_order_relaxed);
  g_stop.store(false, std::memory_order_release);
}

int stopSignal() noexcept { return g_signal.load(std::memory_order_relaxed); }

bool sleepUnlessStopped(std::chrono::nanoseconds duration) {
  using clock = std::chrono::steady_clock;
  const auto end = clock::now() + duration;
  constexpr auto kPoll = std::chrono::milliseconds(5);
  while (!stopRequested()) {
    const auto now = clock::now();
    if (now >= end) return true;
    std::this_thread::sleep_for(std::min<clock::duration>(end - now, kPoll));
  }
  return false;
}

}  // namespace bioaware
