// runtime::Session from one SessionConfig: the config's checks (each field and value named),
// the command language, a simulated session recorded tick for tick and nothing written before
// record(), the recording cap, and the qb devices (a qbmove VSA, a SoftHand) on firmware
// simulators over real ptys; a missing one named by its block.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>
#include <unistd.h>

#include "bioaware/core/model_path.hpp"
#include "bioaware/devices/qb_firmware_sim.hpp"
#include "bioaware/runtime/command_language.hpp"
#include "bioaware/runtime/qbmove_plant.hpp"
#include "bioaware/runtime/session.hpp"
#include "bioaware/runtime/softhand_plant.hpp"
#include "bioaware/softness/fyd.hpp"
#include "devices/serial_watchdog.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::runtime;
using namespace std::chrono_literals;
using bioaware::test::expectInputError;

namespace {

SessionConfig sessionConfig(const std::string& yaml) {
  SessionConfig c;
  parseSessionConfig(yaml, "s.yaml", c);
  return c;
}

std::string sessionTempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("bioaware-session-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d.string();
}

}  // namespace

TEST(SessionConfig, TheQbBlocksAreCheckedLikeTheOthers) {
  const SessionConfig c = sessionConfig("vsa: qbmove\nqbmove: {port: /dev/ttyUSB3, id: 7, baud: 921600, excite: true}\n"
                                 "hand: softhand\nsofthand: {port: /dev/ttyUSB4, attempts: 2}\n");
  EXPECT_EQ(c.qbmove.port, "/dev/ttyUSB3");
  EXPECT_EQ(c.qbmove.id, 7);
  EXPECT_EQ(c.qbmove.baud, 921600);
  EXPECT_TRUE(c.qbmove_excite);
  EXPECT_EQ(c.vsaModel(), "qbmove");
  EXPECT_EQ(c.softhand.attempts, 2);
  EXPECT_EQ(sessionConfig("").vsaModel(), "awas");
  expectInputError([] { sessionConfig("vsa: qbmove\n"); }, "qbmove.port", "missing");
  expectInputError([] { sessionConfig("qbmove: {port: /dev/x}\n"); }, "qbmove", "vsa: qbmove");
  expectInputError([] { sessionConfig("vsa: qbmove\nqbmove: {port: /dev/x, id: 0}\n"); }, "qbmove.id", "0");
  expectInputError([] { sessionConfig("vsa: qbmove\nqbmove: {port: /dev/x, id: 256}\n"); }, "qbmove.id", "256");
  expectInputError([] { sessionConfig("vsa: qbmove\nqbmove: {port: /dev/x, baud: 1234}\n"); }, "qbmove.baud", "1234");
  expectInputError([] { sessionConfig("vsa: qbmove\nqbmove: {port: /dev/x, speed: 3}\n"); }, "qbmove.speed", "unknown key");
  expectInputError([] { sessionConfig("hand: softhand\n"); }, "softhand.port", "missing");
  expectInputError([] { sessionConfig("hand: glove\n"); }, "hand", "glove");
  expectInputError([] { sessionConfig("hand_model: x\n"); }, "hand_model", "hand: softhand");
  expectInputError([] { sessionConfig("vsa: awas\n"); }, "vsa", "awas");
}

TEST(CommandLanguage, TypesOfTheTransportAndTheHandsClosure) {
  static const auto fyd = softness::defaultFydModel();
  CommandContext ctx;
  ctx.fyd = &fyd;
  ctx.token = "abcdefgh";
  ctx.extensions = {"psy_start"};
  CommandMessage m = parseCommand(R"({"type":"hand","closure_percent":42.5,"id":3,"token":"abcdefgh"})", ctx);
  EXPECT_EQ(m.kind, CommandMessage::Kind::Hand);
  EXPECT_EQ(m.closure_percent, 42.5);
  EXPECT_EQ(m.command.id, 3u);
  m = parseCommand(R"({"type":"psy_start","subject":"s","token":"abcdefgh"})", ctx);
  EXPECT_EQ(m.kind, CommandMessage::Kind::Extension);
  EXPECT_EQ(m.body["subject"], "s");
  expectInputError([&] { parseCommand(R"({"type":"psy_start"})", ctx); }, "token", "required");  // a control message
  expectInputError([&] { parseCommand(R"({"type":"hand","closure_percent":"5","token":"abcdefgh"})", ctx); }, "closure_percent", "number");
  expectInputError([&] { parseCommand(R"({"type":"hand","grip":1,"token":"abcdefgh"})", ctx); }, "grip", "unknown field");
  expectInputError([&] { parseCommand(R"({"type":"psy_answer","token":"abcdefgh"})", ctx); }, "type", "psy_answer");
  EXPECT_EQ(parseCommand(R"({"type":"stop"})", ctx).command.type, Command::Type::Stop);  // no token needed
}

TEST(Session, ASimulatedSessionRecordsEveryTickAndNothingBeforeRecord) {
  const std::string dir = sessionTempDir("sim");
  Session s(sessionConfig("ft_sensor: sim\nvsa: none\n"));
  EXPECT_EQ(s.devicesJson().size(), 2u);  // the FYD-2 and the F/T sensor
  EXPECT_EQ(s.devicesJson()[1]["kind"], "ft");
  EXPECT_TRUE(s.recordingJson()["csv"].is_null());
  EXPECT_FALSE(std::filesystem::exists(dir));  // nothing written by building the session
  s.record(dir, "t1");
  s.start();
  std::this_thread::sleep_for(400ms);
  s.stop();
  const Json r = s.recordingJson();
  EXPECT_EQ(r["recorded_samples"], s.loop().ticks());
  EXPECT_GT(s.loop().ticks(), 100u);
  EXPECT_FALSE(r["record_capped"].get<bool>());
  EXPECT_TRUE(std::filesystem::is_regular_file(r["csv"].get<std::string>()));
  EXPECT_TRUE(std::filesystem::is_regular_file(r["mat"].get<std::string>()));
  ASSERT_NE(s.ft(), nullptr);
  EXPECT_GT(s.ft()->samples(), 50u);  // the F/T stream ran beside the loop
  std::filesystem::remove_all(dir);
}

TEST(Session, TheRecordingStopsAtItsCapAndTheLoopGoesOn) {
  const std::string dir = sessionTempDir("cap");
  Session s(sessionConfig("ft_sensor: none\nvsa: none\n"));
  expectInputError([&] { s.record(dir, "x", 1000.0); }, "max_bytes", "65536");
  expectInputError([&] { s.record(dir, "x", std::nan("")); }, "max_bytes", "nan");
  const double cap = 100000.0;  // about 250 rows of CSV and .mat together
  s.record(dir, "cap", cap);
  s.start();
  std::this_thread::sleep_for(1500ms);
  s.stop();
  const Recorder& rec = *s.recorder();
  EXPECT_TRUE(rec.capped());
  EXPECT_LT(rec.samples(), s.loop().ticks());
  EXPECT_EQ(rec.samples() + rec.skipped(), s.loop().ticks());
  // The files: the CSV and the .mat within the cap and the last 100 rows checked after it.
  const double csv = double(std::filesystem::file_size(rec.csvPath()));
  const double per_row = csv / double(rec.samples());
  EXPECT_LT(csv + double(rec.samples()) * double(recordColumns().size()) * 8.0, cap + 100.0 * (per_row + 8.0 * double(recordColumns().size())));
  EXPECT_EQ(s.recordingJson()["record_max_mb"], cap / 1e6);
  std::filesystem::remove_all(dir);
}

TEST(Session, AQbmoveAndASoftHandOnTheirFirmwareSimulators) {
  devices::test::Watchdog watchdog(60s);
  devices::QbFirmwareSim qbmove(std::make_unique<QbmovePlant>(loadQbmoveDeviceModel(findModel("qbmove").string())), 4);
  devices::QbFirmwareSim hand(std::make_unique<SoftHandPlant>(grasp::loadSoftHand(findModel("pisa_iit_softhand").string())), 1);
  qbmove.startThread();
  hand.startThread();
  Session s(sessionConfig("ft_sensor: none\nvsa: qbmove\nqbmove: {port: " + qbmove.devicePath() + ", id: 4, reply_timeout_ms: 200}\n"
                   "hand: softhand\nsofthand: {port: " + hand.devicePath() + ", reply_timeout_ms: 200}\n"));
  const Json d = s.devicesJson();
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[1]["kind"], "vsa");
  EXPECT_EQ(d[1]["name"], "qbmove");
  EXPECT_EQ(d[1]["simulated"], false);
  EXPECT_EQ(d[1]["link"], qbmove.devicePath() + " id 4");
  EXPECT_EQ(d[2]["kind"], "hand");
  s.start();
  ASSERT_EQ(s.hand()->setClosure(60.0), nullptr);
  EXPECT_NE(s.hand()->setClosure(120.0), nullptr);  // beyond 0..100 %: refused
  std::this_thread::sleep_for(4s);
  EXPECT_EQ(qbmove.activation(), 3);  // both motors on while the session runs
  HandPoint hp, last;
  int n = 0;
  while (s.hand()->pop(hp)) last = hp, ++n;
  EXPECT_GT(n, 100);  // 100 Hz
  EXPECT_NEAR(last.closure_percent, 60.0, 2.0);
  EXPECT_EQ(last.reference_percent, 60.0);
  EXPECT_GT(last.current_A, 0.0);  // the bands' load
  ImpedancePoint ip;
  int points = 0;
  while (s.vsa()->pop(ip)) ++points;
  EXPECT_GT(points, 200);  // 200 Hz less the filters' warm-up
  s.stop();
  EXPECT_EQ(qbmove.activation(), 0);  // motors off at the end
  EXPECT_EQ(hand.activation(), 0);
}

TEST(Session, AMissingQbDeviceIsNamedByItsBlock) {
  expectInputError([] { Session s(sessionConfig("vsa: qbmove\nqbmove: {port: /dev/no-such-qbmove}\n")); }, "qbmove.port",
                   "/dev/no-such-qbmove");
  devices::QbFirmwareSim other(std::make_unique<SoftHandPlant>(grasp::loadSoftHand(findModel("pisa_iit_softhand").string())), 9);
  other.startThread();
  // Nothing answers id 1 there; and the SoftHand with id 9 is no qbmove.
  expectInputError([&] { Session s(sessionConfig("vsa: qbmove\nqbmove: {port: " + other.devicePath() + ", reply_timeout_ms: 20}\n")); },
                   "qbmove.port", "no device answers id 1");
  expectInputError([&] { Session s(sessionConfig("vsa: qbmove\nqbmove: {port: " + other.devicePath() + ", id: 9}\n")); }, "qbmove",
                   "is a softhand, not a qbmove");
}
