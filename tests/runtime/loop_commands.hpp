// Test helpers shared by the DeviceLoop suites: build a Command, submit it and tick the loop
// until its reply comes back.
#pragma once

#include <gtest/gtest.h>

#include "bioaware/runtime/device_loop.hpp"

namespace bioaware::runtime::test {

inline Command cmd(Command::Type t, double value = 0.0, ControlMode mode = ControlMode::Stiffness) {
  Command c;
  c.type = t;
  c.value_SI = value;
  c.mode = mode;
  return c;
}

/// Submits `c`, runs `ticks` ticks of 1 ms and returns the loop's reply.
inline CommandReply run(DeviceLoop& loop, const Command& c, int ticks = 1) {
  EXPECT_TRUE(loop.submit(c));
  for (int i = 0; i < ticks; ++i) loop.tickOnce(1e-3);
  CommandReply r;
  EXPECT_TRUE(loop.popReply(r));
  return r;
}

}  // namespace bioaware::runtime::test
