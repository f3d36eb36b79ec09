// Standa 8SMC4/5 XIMC codec. Framing from the 8SMC5 manual "Protocol description" (p.209-210)
// and libximc protosup.c; payload layouts from libximc protocol.xi (docs/protocols.md §2.2). CRCs
// below were computed by hand with a separate bitwise CRC-16/MODBUS (init FFFF, poly A001).
#include <gtest/gtest.h>

#include "lf/hw/ximc_replies.h"
#include "lf/hw/ximc_requests.h"

namespace lf::hw {
namespace {

std::vector<XimcReply> parse(const Bytes& bytes) {
  XimcReplyParser parser;
  std::vector<XimcReply> out;
  for (const auto b : bytes) {
    if (auto r = parser.feed(b)) out.push_back(*r);
  }
  return out;
}

Bytes cat(std::string_view name, const Bytes& rest) {
  Bytes out;
  for (const char c : name) out.push_back(static_cast<std::uint8_t>(c));
  for (const auto b : rest) out.push_back(b);
  return out;
}

// The CRC-16/MODBUS check value of the CRC catalogue: CRC("123456789") = 0x4B37.
TEST(XimcCrc, CatalogueCheckValue) {
  const std::string_view s = "123456789";
  const Bytes b(s.begin(), s.end());
  EXPECT_EQ(ximc_crc16(b), 0x4B37);
  EXPECT_EQ(ximc_crc16({}), 0xFFFF);
}

// docs/protocols.md §2.2 test vector: move to 1000 steps, CRC 0x6708 stored little-endian.
TEST(XimcRequests, MoveTo1000Steps) {
  EXPECT_EQ(encode_ximc_move(1000), (Bytes{0x6D, 0x6F, 0x76, 0x65, 0xE8, 0x03, 0x00, 0x00, 0x00,
                                           0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x08, 0x67}));
}

// movr by -250 steps + 7 microsteps: int32 FFFFFF06, int16 0007, 6 reserved; CRC 0xFC6E.
TEST(XimcRequests, RelativeMoveNegative) {
  EXPECT_EQ(encode_ximc_movr(-250, 7),
            cat("movr", {0x06, 0xFF, 0xFF, 0xFF, 0x07, 0x00, 0, 0, 0, 0, 0, 0, 0x6E, 0xFC}));
}

// Payload-free commands are the four letters alone (protosup.c; 4-byte request sizes).
TEST(XimcRequests, PayloadFreeCommands) {
  EXPECT_EQ(encode_ximc_simple("gpos"), (Bytes{'g', 'p', 'o', 's'}));
  EXPECT_EQ(encode_ximc_simple("gets"), (Bytes{'g', 'e', 't', 's'}));
  EXPECT_EQ(encode_ximc_simple("stop"), (Bytes{'s', 't', 'o', 'p'}));
  EXPECT_EQ(encode_ximc_simple("sstp"), (Bytes{'s', 's', 't', 'p'}));
  EXPECT_THROW(encode_ximc_simple("move"), std::invalid_argument);
}

// smov: Speed 2000, uSpeed 0, Accel 500, Decel 600, AntiplaySpeed 50, 9 reserved; CRC 0x33DF.
TEST(XimcRequests, SpeedSettings) {
  XimcMoveSettings s;
  s.speed_steps_s = 2000;
  s.accel_steps_s2 = 500;
  s.decel_steps_s2 = 600;
  s.antiplay_speed_steps_s = 50;
  const Bytes expected =
      cat("smov", {0xD0, 0x07, 0x00, 0x00, 0x00, 0xF4, 0x01, 0x58, 0x02, 0x32, 0x00, 0x00, 0x00,
                   0x00, 0x00, 0,    0,    0,    0,    0,    0,    0,    0,    0,    0xDF, 0x33});
  EXPECT_EQ(encode_ximc_smov(s).size(), 30u);  // protocol.xi request size
  EXPECT_EQ(encode_ximc_smov(s), expected);
  s.speed_steps_s = 100001;
  EXPECT_THROW(encode_ximc_smov(s), std::invalid_argument);
}

// gpos reply (26 bytes): Position 123456, uPosition -3, EncPosition -2; CRC 0x7519.
TEST(XimcReplies, Position) {
  const auto replies =
      parse(cat("gpos", {0x40, 0xE2, 0x01, 0x00, 0xFD, 0xFF, 0xFE, 0xFF, 0xFF, 0xFF, 0xFF,
                         0xFF, 0xFF, 0xFF, 0,    0,    0,    0,    0,    0,    0x75, 0x19}));
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(std::get<XimcPosition>(replies[0]), (XimcPosition{123456, -3, -2}));
}

// gets reply (54 bytes): moving, "move running" (0x81), power normal, position -1000 + 5,
// speed 250, Ipwr 1200 mA, Upwr 24.00 V, Uusb 5.00 V, 31.5 degC, homed, left limit, 10 free.
TEST(XimcReplies, Status) {
  const Bytes payload = {0x01, 0x81, 0x03, 0x00, 0x00, 0x18, 0xFC, 0xFF, 0xFF, 0x05, 0x00, 0,
                         0,    0,    0,    0,    0,    0,    0,    0xFA, 0x00, 0x00, 0x00, 0x00,
                         0x00, 0xB0, 0x04, 0x60, 0x09, 0x00, 0x00, 0xF4, 0x01, 0x3B, 0x01, 0x20,
                         0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x0A, 0,    0,    0,    0};
  ASSERT_EQ(payload.size(), 48u);
  Bytes bytes = cat("gets", payload);
  bytes.push_back(0x1C);  // CRC 0xE71C
  bytes.push_back(0xE7);
  const auto replies = parse(bytes);
  ASSERT_EQ(replies.size(), 1u);
  const auto& s = std::get<XimcStatus>(replies[0]);
  EXPECT_TRUE(s.busy());
  EXPECT_FALSE(s.last_command_failed());
  EXPECT_EQ(s.mv_cmd_sts & 0x3F, 1);  // last command move
  EXPECT_EQ(s.pwr_sts, 3);
  EXPECT_EQ(s.position_steps, -1000);
  EXPECT_EQ(s.microsteps, 5);
  EXPECT_EQ(s.speed_steps_s, 250);
  EXPECT_EQ(s.ipwr_ma, 1200);
  EXPECT_EQ(s.upwr_10mv, 2400);
  EXPECT_EQ(s.uusb_10mv, 500);
  EXPECT_EQ(s.temperature_0_1c, 315);
  EXPECT_EQ(s.flags, 0x20u);
  EXPECT_TRUE(s.left_limit());
  EXPECT_FALSE(s.right_limit());
  EXPECT_FALSE(s.alarm());
  EXPECT_EQ(s.cmd_buffer_free, 10);
}

// gser (10 bytes): serial 4027 = 0x0FBB, CRC 0xC314; acks are bare echoes.
TEST(XimcReplies, SerialAndAcks) {
  Bytes bytes = cat("gser", {0xBB, 0x0F, 0x00, 0x00, 0x14, 0xC3});
  for (const char c : std::string_view("movestop\0\0\0sstp", 16))
    bytes.push_back(static_cast<std::uint8_t>(c));
  const auto replies = parse(bytes);
  ASSERT_EQ(replies.size(), 4u);
  EXPECT_EQ(std::get<XimcSerial>(replies[0]).serial, 4027u);
  EXPECT_EQ(std::get<XimcAck>(replies[1]).command, ximc_name("move"));
  EXPECT_EQ(std::get<XimcAck>(replies[2]).command, ximc_name("stop"));
  EXPECT_EQ(std::get<XimcAck>(replies[3]).command, ximc_name("sstp"));  // zero padding skipped
}

// Manual p.209: errc / errd / errv are the controller's error replies.
TEST(XimcReplies, EveryDeviceError) {
  const auto replies = parse(cat("errc", cat("errd", cat("errv", {}))));
  ASSERT_EQ(replies.size(), 3u);
  EXPECT_EQ(std::get<XimcError>(replies[0]).error, XimcDeviceError::kUnknownCommand);
  EXPECT_EQ(std::get<XimcError>(replies[1]).error, XimcDeviceError::kBadData);
  EXPECT_EQ(std::get<XimcError>(replies[2]).error, XimcDeviceError::kValueOutOfRange);
  for (const auto& r : replies) EXPECT_FALSE(to_string(std::get<XimcError>(r).error).empty());
}

TEST(XimcReplies, FaultsAreReported) {
  // gser with the CRC bytes swapped, then four bytes that are no reply.
  const auto replies = parse(cat("gser", {0xBB, 0x0F, 0x00, 0x00, 0xC3, 0x14, 'a', 'b', 'c', 'd'}));
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(std::get<XimcReplyFault>(replies[0]), XimcReplyFault::kCrcMismatch);
  EXPECT_EQ(std::get<XimcReplyFault>(replies[1]), XimcReplyFault::kUnknownReply);
}

}  // namespace
}  // namespace lf::hw
