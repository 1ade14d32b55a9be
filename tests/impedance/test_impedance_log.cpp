// Reading VSA logs: bad logs are named by file, line and column.
#include <gtest/gtest.h>

#include "bioaware/impedance/impedance_log.hpp"
#include "test_util.hpp"

using namespace bioaware::impedance;
using bioaware::test::expectInputError;

namespace {
const std::string kHeader = "t_s,q_rad,theta1_rad,theta2_rad,tau1_Nm,tau2_Nm,tau_spring_Nm,tau_ext_Nm\n";
}

TEST(ImpedanceLog, ReadsColumnsInAnyOrderIgnoringExtras) {
  const auto log = parseImpedanceLog(
      "extra,tau_ext_Nm,tau_spring_Nm,tau2_Nm,tau1_Nm,theta2_rad,theta1_rad,q_rad,t_s\n"
      "9,8,7,6,5,4,3,2,0.000\n"
      "9,1,1,1,1,1,1,1,0.001\n",
      "log.csv");
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0].q_rad, 2.0);
  EXPECT_EQ(log[0].tau_ext_Nm, 8.0);
  EXPECT_EQ(log[0].tau_spring_Nm, 7.0);
  EXPECT_EQ(log[1].t_s, 0.001);
}

TEST(ImpedanceLog, BadLogsNameLineAndColumn) {
  expectInputError([] { parseImpedanceLog("t_s,q_rad\n0,0\n1,1\n", "log.csv"); }, "log.csv", "missing column 'theta1_rad'");
  expectInputError([] { parseImpedanceLog(kHeader + "0,0,0,0,0,0,0,0\n0.001,nan,0,0,0,0,0,0\n", "log.csv"); },
                   "log.csv:3", "q_rad");
  expectInputError([] { parseImpedanceLog(kHeader + "0,0,0,0,0,0,0,0\n0.002,0,0,0,0,0,0,0\n0.001,0,0,0,0,0,0,0\n", "log.csv"); },
                   "log.csv:4", "t_s");
  expectInputError([] { parseImpedanceLog(kHeader + "0,0,0,0,0,0,0,0\n", "log.csv"); }, "log.csv", "at least 2");
  expectInputError([] { parseImpedanceLog(kHeader + "0,0,0,0,0,0,0\n", "log.csv"); }, "log.csv:2", "cells");
}
