// parseMessage: every field checked and named; units converted at the boundary.
#include <gtest/gtest.h>

#include "bioaware/server/protocol.hpp"
#include "bioaware/softness/fyd.hpp"
#include "test_util.hpp"

using namespace bioaware::server;
using namespace bioaware::runtime;
using bioaware::test::expectInputError;

namespace {
ProtocolContext ctx(const std::string& token = "") {
  static const auto fyd = bioaware::softness::defaultFydModel();
  ProtocolContext c;
  c.token = token;
  c.fyd = &fyd;
  return c;
}
}  // namespace

TEST(Protocol, ConfigureConvertsUnits) {
  Message m = parseMessage(R"({"type":"configure","stiffness_N_per_mm":0.5,"id":4})", ctx());
  EXPECT_EQ(m.command.type, Command::Type::Configure);
  EXPECT_EQ(m.command.mode, ControlMode::Stiffness);
  EXPECT_DOUBLE_EQ(m.command.value_SI, 500.0);
  EXPECT_EQ(m.command.id, 4u);
  m = parseMessage(R"({"type":"configure","xi_N_per_mm4":7.3e-5})", ctx());
  EXPECT_EQ(m.command.mode, ControlMode::Fa);
  EXPECT_NEAR(m.command.value_SI, 7.3e7, 1e-3);
  m = parseMessage(R"({"type":"configure","specimen":"SS3"})", ctx());
  EXPECT_EQ(m.specimen, "SS3");
  EXPECT_NEAR(m.command.value_SI, 118.0, 1e-9);  // table 4.1: 0.118 N/mm
  m = parseMessage(R"({"type":"manual","stretch_deg":45})", ctx());
  EXPECT_NEAR(m.command.value_SI, 0.785398163, 1e-8);
}

TEST(Protocol, MalformedMessagesNameTheField) {
  expectInputError([] { parseMessage("{", ctx()); }, "message", "JSON");
  expectInputError([] { parseMessage("3", ctx()); }, "message", "object");
  expectInputError([] { parseMessage(R"({"type":"fly"})", ctx()); }, "type", "unknown");
  expectInputError([] { parseMessage(R"({"type":"press","force_N":"3"})", ctx()); }, "force_N", "number");
  expectInputError([] { parseMessage(R"({"type":"press","count":2.5})", ctx()); }, "count", "integer");
  expectInputError([] { parseMessage(R"({"type":"stop","x":1})", ctx()); }, "x", "unknown field");
  expectInputError([] { parseMessage(R"({"type":"configure","specimen":"SS0"})", ctx()); }, "specimen", "SS0");
  expectInputError([] { parseMessage(std::string(5000, ' ') + "{}", ctx()); }, "message", "too large");
}

TEST(Protocol, TokenOnEveryControlMessageButStop) {
  const auto c = ctx("abcdefgh");
  expectInputError([&] { parseMessage(R"({"type":"start"})", c); }, "token", "required");
  expectInputError([&] { parseMessage(R"({"type":"start","token":"abcdefgX"})", c); }, "token", "match");
  EXPECT_EQ(parseMessage(R"({"type":"start","token":"abcdefgh"})", c).command.type, Command::Type::Start);
  EXPECT_EQ(parseMessage(R"({"type":"stop"})", c).command.type, Command::Type::Stop);
  EXPECT_FALSE(sameToken("abc", "abcd"));
  EXPECT_TRUE(sameToken("abcd", "abcd"));
}

TEST(Protocol, RefusalsStateTheDeviceLimits) {
  DeviceLimits l;
  l.sigma_min_N_per_m = 20.3, l.sigma_max_N_per_m = 1200.0, l.xi_min_N_per_m4 = 1e7, l.xi_max_N_per_m4 = 4e8, l.force_max_N = 4.5;
  l.stretch_min_rad = 0.1745, l.stretch_max_rad = 1.396;
  CommandReply r;
  r.type = Command::Type::Configure;
  r.mode = ControlMode::Stiffness;
  r.value_SI = 1500.0;  // 1.5 N/mm
  r.reason = "stiffness beyond the device's range";
  EXPECT_EQ(replyJson(r, l)["reason"], "stiffness 1.5 N/mm beyond the device's 0.0203\xE2\x80\x93" "1.2 N/mm");
  r.type = Command::Type::Press;
  r.value_SI = 9.0;
  r.reason = "press force beyond the finger's range";
  EXPECT_EQ(replyJson(r, l)["reason"], "press force 9 N beyond the finger's 0.05\xE2\x80\x93" "4.5 N");
  r.reason = "device not running: start first";  // no limit to state
  EXPECT_EQ(replyJson(r, l)["reason"], "device not running: start first");
  r.accepted = true;
  r.reason = "";
  EXPECT_EQ(replyJson(r, l), replyJson(r));
}
