// The qbrobotics frame: qbAPI's own frames byte for byte (hand-computed XOR checksums), the
// big-endian 16-bit values, every single-bit error of command, payload or checksum caught, and
// the parser's recovery from garbage, stray headers, bad lengths and partial frames.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "bioaware/devices/qb_protocol.hpp"

using namespace bioaware::devices::qb;

namespace {

std::vector<std::uint8_t> bytesOf(const Frame& f) {
  std::vector<std::uint8_t> out(kMaxFrame);
  out.resize(encode(f, out.data(), out.size()));
  return out;
}

std::vector<Frame> parse(FrameParser& p, const std::vector<std::uint8_t>& bytes) {
  std::vector<Frame> got;
  for (std::uint8_t b : bytes) p.feed(b, [&](const Frame& f) { got.push_back(f); });
  return got;
}

Frame setInputs(std::uint8_t id, std::int16_t a, std::int16_t b) {
  Frame f;
  f.id = id;
  f.command = kSetInputs;
  f.length = 4;
  putI16(f.payload.data(), a);
  putI16(f.payload.data() + 2, b);
  return f;
}

}  // namespace

TEST(QbProtocol, FramesAreQbApisByteForByte) {
  // commPing(id 65): ':' ':' 65 2 CMD_PING CMD_PING.
  Frame ping;
  ping.id = 65;
  ping.command = kPing;
  EXPECT_EQ(bytesOf(ping), (std::vector<std::uint8_t>{0x3A, 0x3A, 65, 2, 0, 0}));
  // commActivate(id 1, true): length 3, CMD_ACTIVATE (128), 3, checksum 128 ^ 3 = 0x83.
  Frame act;
  act.id = 1;
  act.command = kActivate;
  act.length = 1;
  act.payload[0] = kActivateBoth;
  EXPECT_EQ(bytesOf(act), (std::vector<std::uint8_t>{0x3A, 0x3A, 1, 3, 0x80, 0x03, 0x83}));
  // commSetInputs(id 1, {1000, -1000}): big-endian 0x03E8 and 0xFC18; checksum by hand:
  // 0x82 ^ 0x03 = 0x81, ^ 0xE8 = 0x69, ^ 0xFC = 0x95, ^ 0x18 = 0x8D.
  EXPECT_EQ(bytesOf(setInputs(1, 1000, -1000)),
            (std::vector<std::uint8_t>{0x3A, 0x3A, 1, 6, 0x82, 0x03, 0xE8, 0xFC, 0x18, 0x8D}));
  // commGetInfo(id 1, INFO_ALL): length 5, CMD_GET_INFO, type 0 (2 bytes), 0, checksum 6.
  Frame info;
  info.id = 1;
  info.command = kGetInfo;
  info.length = 3;
  EXPECT_EQ(bytesOf(info), (std::vector<std::uint8_t>{0x3A, 0x3A, 1, 5, 6, 0, 0, 0, 6}));
}

TEST(QbProtocol, SixteenBitValuesAreBigEndianAndSigned) {
  std::uint8_t b[2];
  for (int v : {0, 1, -1, 255, 256, 32767, -32768, 19000, -26000}) {
    putI16(b, static_cast<std::int16_t>(v));
    EXPECT_EQ(b[0], static_cast<std::uint8_t>((static_cast<std::uint16_t>(v) >> 8) & 0xFF));
    EXPECT_EQ(getI16(b), v);
  }
  EXPECT_EQ(checksum(nullptr, 0), 0);
}

TEST(QbProtocol, ParsesFramesSplitAnywhereAndBackToBack) {
  const auto a = bytesOf(setInputs(3, 1234, -4321));
  Frame g;
  g.id = 3;
  g.command = kGetMeasurements;
  g.length = 6;
  for (int i = 0; i < 6; ++i) g.payload[std::size_t(i)] = std::uint8_t(0x3A + i);  // ':' inside a payload
  const auto b = bytesOf(g);
  std::vector<std::uint8_t> all = a;
  all.insert(all.end(), b.begin(), b.end());
  FrameParser p;
  const auto got = parse(p, all);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].id, 3);
  EXPECT_EQ(got[0].command, kSetInputs);
  EXPECT_EQ(getI16(got[0].payload.data()), 1234);
  EXPECT_EQ(getI16(got[0].payload.data() + 2), -4321);
  EXPECT_EQ(got[1].length, 6);
  EXPECT_EQ(got[1].payload[0], 0x3A);
  EXPECT_EQ(p.counters().garbage_bytes, 0u);
}

TEST(QbProtocol, EverySingleBitErrorOfCommandPayloadOrChecksumIsCaught) {
  const auto good = bytesOf(setInputs(7, 30000, -12345));
  int caught = 0, flips = 0;
  for (std::size_t byte = 4; byte < good.size(); ++byte) {  // command .. checksum
    for (int bit = 0; bit < 8; ++bit) {
      auto bad = good;
      bad[byte] ^= std::uint8_t(1u << bit);
      FrameParser p;
      const auto got = parse(p, bad);
      ++flips;
      caught += got.empty() && p.counters().bad_checksums == 1;
    }
  }
  EXPECT_EQ(caught, flips);
  // The id is outside the checksum (as in qbAPI): a flipped id bit addresses another device,
  // which the firmware of this one then ignores.
  auto other = good;
  other[2] ^= 0x04;
  FrameParser p;
  const auto got = parse(p, other);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 7 ^ 0x04);
}

TEST(QbProtocol, ResynchronisesAfterGarbageStrayHeadersAndBadFrames) {
  const auto frame = bytesOf(setInputs(1, 100, -100));
  std::vector<std::uint8_t> line = {0x00, 0x3A, 0x17, 0x3A, 0x3A, 0x3A, 0xFF};  // stray ':' and "::" with a bad length
  auto corrupted = frame;
  corrupted.back() ^= 0x40;  // a whole frame with a wrong checksum: dropped, re-scanned
  line.insert(line.end(), corrupted.begin(), corrupted.end());
  line.insert(line.end(), {0x3A, 0x3A, 1, 0});  // a length below 2: impossible
  line.insert(line.end(), frame.begin(), frame.end());
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) line.push_back(std::uint8_t(rng() & 0xFF));
  line.insert(line.end(), frame.begin(), frame.end());
  FrameParser p;
  auto got = parse(p, line);
  while (p.midFrame()) p.abandon([&](const Frame& f) { got.push_back(f); });  // the line goes quiet
  // Random noise may hold a valid-looking frame by chance only with a right checksum; the two
  // real frames are there, in order, whatever came before each.
  int real = 0;
  for (const Frame& f : got) real += f.id == 1 && f.command == kSetInputs && getI16(f.payload.data()) == 100;
  EXPECT_EQ(real, 2);
  EXPECT_GE(p.counters().bad_checksums, 1u);
  EXPECT_GE(p.counters().bad_lengths, 2u);
  EXPECT_GT(p.counters().garbage_bytes, 7u);
}

TEST(QbProtocol, APartialFrameAbandonedGivesBackTheFramesInsideIt) {
  // A false header, then a whole frame: the parser waits for the false frame's bytes; the
  // line going quiet (abandon) re-scans and finds the real one.
  const auto frame = bytesOf(setInputs(2, 5, 6));
  std::vector<std::uint8_t> line = {0x3A, 0x3A, 9, 40};  // announces 40 bytes that never come
  line.insert(line.end(), frame.begin(), frame.end());
  FrameParser p;
  auto got = parse(p, line);
  EXPECT_TRUE(got.empty());
  EXPECT_TRUE(p.midFrame());
  while (p.midFrame()) p.abandon([&](const Frame& f) { got.push_back(f); });
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 2);
  EXPECT_EQ(getI16(got[0].payload.data() + 2), 6);
}

TEST(QbProtocol, EncodeRefusesWhatDoesNotFit) {
  Frame f;
  f.length = kMaxPayload + 1;
  std::uint8_t out[kMaxFrame + 8];
  EXPECT_EQ(encode(f, out, sizeof out), 0u);
  f.length = 4;
  EXPECT_EQ(encode(f, out, 5), 0u);
  EXPECT_EQ(encode(f, out, 10), 10u);
}
