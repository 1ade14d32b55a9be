// The FYD-2 board protocol: CRC check value, encoding, and a parser that survives garbage,
// stray start bytes, corrupted checksums, bad lengths and byte-by-byte delivery.
#include "bioaware/devices/fyd2_board_protocol.hpp"

#include <gtest/gtest.h>

#include <boost/crc.hpp>
#include <random>

#include <cstring>
#include <vector>

using namespace bioaware::devices::fyd2;

namespace {
std::vector<std::uint8_t> bytesOf(std::uint8_t command, std::vector<std::uint8_t> payload) {
  Frame f;
  f.command = command;
  f.length = static_cast<std::uint8_t>(payload.size());
  for (std::size_t i = 0; i < payload.size(); ++i) f.payload[i] = payload[i];
  std::vector<std::uint8_t> out(kMaxFrame);
  out.resize(encode(f, out.data(), out.size()));
  return out;
}

std::vector<Frame> parseAll(FrameParser& p, const std::vector<std::uint8_t>& bytes) {
  std::vector<Frame> frames;
  for (auto b : bytes) p.feed(b, [&](const Frame& f) { frames.push_back(f); });
  return frames;
}
}  // namespace

TEST(Fyd2Protocol, Crc16CcittFalseCheckValue) {
  const char* check = "123456789";
  EXPECT_EQ(crc16(reinterpret_cast<const std::uint8_t*>(check), std::strlen(check)), 0x29B1);
  EXPECT_EQ(crc16(nullptr, 0), 0xFFFF);
}

TEST(Fyd2Protocol, Crc16AgreesWithBoostOnRandomData) {
  // An independent implementation: Boost.CRC's crc_optimal<16, 0x1021, 0xFFFF, 0, false, false>.
  std::mt19937 rng(3);
  for (std::size_t n : {1u, 2u, 7u, 37u, 1000u}) {
    std::vector<std::uint8_t> data(n);
    for (auto& b : data) b = static_cast<std::uint8_t>(rng());
    boost::crc_ccitt_type peer;
    peer.process_bytes(data.data(), data.size());
    EXPECT_EQ(crc16(data.data(), data.size()), peer.checksum()) << n;
    // Incremental use (the initial value carries the running CRC) gives the same.
    EXPECT_EQ(crc16(data.data() + n / 2, n - n / 2, crc16(data.data(), n / 2)), peer.checksum()) << n;
  }
}

TEST(Fyd2Protocol, EncodeLayout) {
  const auto b = bytesOf(kSetCurrents, {0x10, 0x27, 0xF0, 0xD8});
  ASSERT_EQ(b.size(), 9u);
  EXPECT_EQ(b[0], kStartByte);
  EXPECT_EQ(b[1], 4);
  EXPECT_EQ(b[2], kSetCurrents);
  const std::uint16_t crc = crc16(b.data() + 1, 6);
  EXPECT_EQ(b[7], crc >> 8);
  EXPECT_EQ(b[8], crc & 0xFF);
  Frame big;
  big.length = kMaxPayload + 1;
  std::uint8_t out[kMaxFrame + 8];
  EXPECT_EQ(encode(big, out, sizeof out), 0u);
  std::uint8_t p[4];
  putI32(p, -123456);
  EXPECT_EQ(getI32(p), -123456);
  putU16(p, 4095);
  EXPECT_EQ(getU16(p), 4095);
}

TEST(Fyd2Protocol, ParserFindsFramesAmidGarbage) {
  FrameParser p;
  std::vector<std::uint8_t> stream = {0x00, 0x13, 0x37};
  const auto a = bytesOf(kReadEncoders | kReplyBit, {1, 2, 3, 4});
  const auto b = bytesOf(kStop | kReplyBit, {});
  stream.insert(stream.end(), a.begin(), a.end());
  stream.push_back(0x42);
  stream.insert(stream.end(), b.begin(), b.end());
  const auto frames = parseAll(p, stream);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].command, kReadEncoders | kReplyBit);
  EXPECT_EQ(frames[0].length, 4);
  EXPECT_EQ(frames[0].payload[3], 4);
  EXPECT_EQ(frames[1].command, kStop | kReplyBit);
  EXPECT_EQ(p.counters().garbage_bytes, 4u);
  EXPECT_EQ(p.counters().frames, 2u);
}

TEST(Fyd2Protocol, CorruptedChecksumIsCountedAndTheNextFrameSurvives) {
  FrameParser p;
  auto bad = bytesOf(kPing | kReplyBit, {1, 3});
  bad.back() ^= 0x40;
  const auto good = bytesOf(kPing | kReplyBit, {1, 3});
  auto stream = bad;
  stream.insert(stream.end(), good.begin(), good.end());
  const auto frames = parseAll(p, stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(p.counters().bad_checksums, 1u);
  // Every single-bit error in any byte of a frame is caught (CRC-16 detects all of them).
  for (std::size_t i = 1; i < good.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      FrameParser q;
      auto flipped = good;
      flipped[i] ^= static_cast<std::uint8_t>(1 << bit);
      int delivered = 0;
      for (auto byte : flipped) q.feed(byte, [&](const Frame&) { ++delivered; });
      EXPECT_EQ(delivered, 0) << "byte " << i << " bit " << bit;
    }
  }
}

TEST(Fyd2Protocol, StrayStartByteCannotHideTheRealFrame) {
  // 0xA5 then a plausible length swallows the real frame; the re-scan recovers it.
  FrameParser p;
  std::vector<std::uint8_t> stream = {kStartByte, 12};
  const auto real = bytesOf(kReadLoadCell | kReplyBit, {0x10, 0x27, 0});
  stream.insert(stream.end(), real.begin(), real.end());
  auto frames = parseAll(p, stream);
  EXPECT_TRUE(frames.empty());  // the false frame waits for 17 bytes, 10 came
  EXPECT_TRUE(p.midFrame());
  while (p.midFrame()) p.abandon([&](const Frame& f) { frames.push_back(f); });  // the line went quiet
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].command, kReadLoadCell | kReplyBit);
  EXPECT_EQ(getU16(frames[0].payload.data()), 10000);
  // More bytes after it make the false frame fail its CRC: recovered without a pause too.
  FrameParser r;
  auto longer = stream;
  for (int k = 0; k < 3; ++k) longer.insert(longer.end(), real.begin(), real.end());
  EXPECT_EQ(parseAll(r, longer).size(), 4u);
  // A length above the maximum is rejected at once.
  FrameParser q;
  std::vector<std::uint8_t> s2 = {kStartByte, 200};
  s2.insert(s2.end(), real.begin(), real.end());
  EXPECT_EQ(parseAll(q, s2).size(), 1u);
  EXPECT_EQ(q.counters().bad_lengths, 1u);
}

TEST(Fyd2Protocol, PartialFrameWaitsAndResetDropsIt) {
  FrameParser p;
  const auto f = bytesOf(kPing | kReplyBit, {1, 3});
  std::vector<std::uint8_t> half(f.begin(), f.begin() + 3);
  EXPECT_TRUE(parseAll(p, half).empty());
  EXPECT_TRUE(p.midFrame());
  p.reset();
  EXPECT_FALSE(p.midFrame());
  EXPECT_EQ(parseAll(p, f).size(), 1u);
}
