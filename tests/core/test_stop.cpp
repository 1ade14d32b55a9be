// The stop flag: raised by SIGTERM/SIGINT through the installed handlers, by requestStop(),
// and waking sleepUnlessStopped early.
#include "bioaware/core/stop.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <thread>

namespace bioaware {
namespace {

using namespace std::chrono_literals;

TEST(Stop, SignalsRaiseTheFlagOnce) {
  installStopSignalHandlers();
  const StopListener polling;  // without one, the signal would end this test process
  for (int sig : {SIGTERM, SIGINT}) {
    clearStopRequest();
    EXPECT_FALSE(stopRequested());
    std::raise(sig);  // the handler runs before raise returns (single-threaded delivery)
    EXPECT_TRUE(stopRequested());
    EXPECT_EQ(stopSignal(), sig);
  }
  clearStopRequest();
  EXPECT_EQ(stopSignal(), 0);
}

TEST(StopDeathTest, WithoutAListenerASignalEndsTheProcess) {
  // A command that polls nothing is not kept alive by the handlers.
  EXPECT_EXIT(
      {
        installStopSignalHandlers();
        std::raise(SIGTERM);
        std::_Exit(0);  // not reached
      },
      ::testing::KilledBySignal(SIGTERM), "");
}

TEST(StopDeathTest, ASecondSignalOfTheSameKindEndsTheProcess) {
  EXPECT_EXIT(
      {
        installStopSignalHandlers();
        const StopListener polling;
        std::raise(SIGINT);  // the orderly stop ...
        if (!stopRequested()) std::_Exit(3);
        std::raise(SIGINT);  // ... and the user insisting
        std::_Exit(0);
      },
      ::testing::KilledBySignal(SIGINT), "");
}

TEST(Stop, SleepEndsWhenAStopIsRequested) {
  clearStopRequest();
  EXPECT_TRUE(sleepUnlessStopped(1ms));  // nothing asked: sleeps its time
  std::thread stopper([] {
    std::this_thread::sleep_for(20ms);
    requestStop();
  });
  // A 60 s sleep that returns at all proves the early wake (ctest's timeout would fail it).
  EXPECT_FALSE(sleepUnlessStopped(60s));
  stopper.join();
  EXPECT_TRUE(stopRequested());
  EXPECT_EQ(stopSignal(), 0);
  clearStopRequest();
}

}  // namespace
}  // namespace bioaware
