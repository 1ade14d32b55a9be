// Stop requests for long-running work (CLI sessions, device loops, streams, simulations):
// SIGINT/SIGTERM or a caller raise one process-wide flag that every loop polls.
#pragma once

#include <chrono>

namespace bioaware {

/// Installs SIGINT and SIGTERM handlers that raise the stop flag. While a StopListener
/// exists (a loop that polls the flag is running), the first signal asks for an orderly stop
/// (motors stopped, recordings closed) and a second one of the same kind ends the process at
/// once with the default action; with no listener, a signal ends the process at once, as it
/// did without handlers (a command that polls nothing). Idempotent.
void installStopSignalHandlers();

/// Declares, for its lifetime, that this process polls stopRequested() (a device loop, a
/// session, a stream, a simulation): SIGINT/SIGTERM then stop it in order. Nestable, any thread.
class StopListener {
 public:
  StopListener() noexcept;
  ~StopListener();
  StopListener(const StopListener&) = delete;
  StopListener& operator=(const StopListener&) = delete;
};

/// True once a stop was requested (a signal, or requestStop()). Lock-free, async-signal-safe.
bool stopRequested() noexcept;

/// Raises the flag, as a signal would (tests, a GUI's stop button, an end of input).
void requestStop() noexcept;

/// Lowers the flag (tests, or a server that runs several sessions in one process).
void clearStopRequest() noexcept;

/// The signal that raised the flag (SIGINT, SIGTERM), 0 if none or requestStop().
int stopSignal() noexcept;

/// Sleeps for `duration`, waking early when a stop is requested; false when it did.
/// Polls every 5 ms at most, so a waiting thread answers a signal within 5 ms.
bool sleepUnlessStopped(std::chrono::nanoseconds duration);

}  // namespace bioaware
