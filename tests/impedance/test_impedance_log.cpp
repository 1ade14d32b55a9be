// Reading VSA logs: bad logs are named by file, line and column.
#include <gtest/gtest.h>

#include <cmath>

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
  expectInputError([] { parseImpedanceLog(kHeader + "0,0,0,0,0,0,0,0\n,1,0,0,0,0,0,0\n", "log.csv"); }, "log.csv:3",
                   "column 't_s': empty cell");
  expectInputError([] { parseImpedanceLog(kHeader + "0,0,0,0,0,0,0,0\n0.002,0,0,0,0,0,0,0\n0.001,0,0,0,0,0,0,0\n", "log.csv"); },
                   "log.csv:4", "t_s");
  expectInputError([] { parseImpedanceLog(kHeader + "0,0,0,0,0,0,0,0\n", "log.csv"); }, "log.csv", "at least 2");
  expectInputError([] { parseImpedanceLog(kHeader + "0,0,0,0,0,0,0\n", "log.csv"); }, "log.csv:2", "cells");
}

TEST(ImpedanceLog, EmptySensorCellsAreGapsReadAsNaN) {
  // What `impedance simulate --faults` writes for a sensor that delivered nothing (a NaN fault).
  const auto log = parseImpedanceLog(kHeader + "0,1,2,3,4,5,6,7\n0.001,1,2,3,4,5,,7\n0.002,,2,3,4,5,6,\n", "log.csv");
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[0].tau_spring_Nm, 6.0);
  EXPECT_TRUE(std::isnan(log[1].tau_spring_Nm));
  EXPECT_EQ(log[1].tau_ext_Nm, 7.0);
  EXPECT_TRUE(std::isnan(log[2].q_rad));
  EXPECT_TRUE(std::isnan(log[2].tau_ext_Nm));
  EXPECT_EQ(log[2].t_s, 0.002);
}

TEST(ImpedanceLog, SpreadsheetExportsAreRead) {
  // Excel: a byte-order mark, CRLF, and ';' in a locale whose decimal separator is '.'.
  const std::string text = "\xEF\xBB\xBFt_s;q_rad;theta1_rad;theta2_rad;tau1_Nm;tau2_Nm;tau_spring_Nm;tau_ext_Nm\r\n"
                           "0;1;2;3;4;5;6;7\r\n0.001;1.5;2;3;4;5;6;7\r\n";
  const auto log = parseImpedanceLog(text, "excel.csv");
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[1].q_rad, 1.5);
}
