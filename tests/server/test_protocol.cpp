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
