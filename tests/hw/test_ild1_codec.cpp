// optoNCDT 1302/1402 codec against byte vectors from the manuals and from working drivers
// (restated in docs/protocols.md §1.2).
#include <gtest/gtest.h>

#include "lf/hw/ild1_commands.h"
#include "lf/hw/ild1_value_stream.h"

namespace lf::hw {
namespace {

std::vector<Ild1StreamItem> parse_values(const Bytes& bytes) {
  Ild1ValueParser parser;
  std::vector<Ild1StreamItem> items;
  for (const auto b : bytes) {
    if (auto item = parser.feed(b)) items.push_back(*item);
  }
  if (auto item = parser.flush()) items.push_back(*item);
  return items;
}

std::vector<Ild1ReplyItem> parse_replies(const Bytes& bytes, Ild1ReplyParser& parser) {
  std::vector<Ild1ReplyItem> items;
  for (const auto b : bytes) {
    if (auto item = parser.feed(b)) items.push_back(std::move(*item));
  }
  return items;
}

// ILD1700 manual p.61 worked example: 2099 -> H = 0x90, L = 0x33.
TEST(Ild1ValueStream, ManualExample2099) {
  const auto items = parse_values({0x90, 0x33});
  ASSERT_EQ(items.size(), 1u);
  ASSERT_TRUE(items[0].raw);
  EXPECT_EQ(*items[0].raw, 2099);
  EXPECT_EQ(encode_ild1_value(2099), (std::array<std::uint8_t, 2>{0x90, 0x33}));
}

// Full-scale ends by hand: 16383 = 0x7F<<7 | 0x7F; 0 = 0x80, 0x00.
TEST(Ild1ValueStream, ExtremeValues) {
  const auto items = parse_values({0xFF, 0x7F, 0x80, 0x00});
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(*items[0].raw, 16383);
  EXPECT_EQ(*items[1].raw, 0);
}

// ILD1402 p.34: the flag bit resynchronises; "two H in a row" and "two L in a row" are faults.
TEST(Ild1ValueStream, ResynchronisesOnTheFlagBit) {
  // L alone, H H L (first H dropped), L alone, trailing H.
  const auto items = parse_values({0x33, 0x90, 0x91, 0x01, 0x02, 0x85});
  ASSERT_EQ(items.size(), 5u);
  EXPECT_FALSE(items[0].raw);
  EXPECT_EQ(items[0].fault, Ild1StreamFault::kLowWithoutHigh);
  EXPECT_FALSE(items[1].raw);
  EXPECT_EQ(items[1].fault, Ild1StreamFault::kHighWithoutLow);
  ASSERT_TRUE(items[2].raw);
  EXPECT_EQ(*items[2].raw, (0x11 << 7) | 0x01);
  EXPECT_EQ(items[3].fault, Ild1StreamFault::kLowWithoutHigh);
  EXPECT_FALSE(items[4].raw);
  EXPECT_EQ(items[4].fault, Ild1StreamFault::kHighWithoutLow);
}

// Thesis §7.8.3: 12-bit values are valid for raw 40..4055.
TEST(Ild1ValueStream, TwelveBitRangeFromTheThesis) {
  using C = Ild1Condition;
  EXPECT_EQ(classify_ild1_value(39, Ild1Resolution::k12Bit), C::kOutOfRange);
  EXPECT_EQ(classify_ild1_value(40, Ild1Resolution::k12Bit), C::kMeasured);
  EXPECT_EQ(classify_ild1_value(4055, Ild1Resolution::k12Bit), C::kMeasured);
  EXPECT_EQ(classify_ild1_value(4056, Ild1Resolution::k12Bit), C::kOutOfRange);
  EXPECT_EQ(classify_ild1_value(4096, Ild1Resolution::k12Bit), C::kUndefined);
  EXPECT_EQ(to_distance_status(C::kOutOfRange), DistanceStatus::kNoTarget);
  EXPECT_EQ(to_distance_status(C::kMeasured), DistanceStatus::kValid);
  EXPECT_EQ(to_distance_status(C::kUndefined), DistanceStatus::kError);
}

// 14-bit error codes (ILD1402 p.31; 1302/1402 drivers, docs/protocols.md §1.2.6).
TEST(Ild1ValueStream, EveryFourteenBitErrorCode) {
  using C = Ild1Condition;
  struct Case {
    std::uint16_t raw;
    C condition;
    DistanceStatus status;
  };
  const Case cases[] = {
      {16368, C::kMeasured, DistanceStatus::kValid},
      {16369, C::kUndefined, DistanceStatus::kError},
      {16370, C::kNoObject, DistanceStatus::kNoTarget},
      {16372, C::kTooClose, DistanceStatus::kNoTarget},
      {16374, C::kTooFar, DistanceStatus::kNoTarget},
      {16376, C::kCannotEvaluate, DistanceStatus::kError},
      {16378, C::kLaserOff, DistanceStatus::kError},
      {16380, C::kMovingTowards, DistanceStatus::kError},
      {16382, C::kMovingAway, DistanceStatus::kError},
      {16383, C::kInternalError, DistanceStatus::kError},
  };
  for (const auto& c : cases) {
    const auto condition = classify_ild1_value(c.raw, Ild1Resolution::k14Bit);
    EXPECT_EQ(condition, c.condition) << c.raw;
    EXPECT_EQ(to_distance_status(condition), c.status) << c.raw;
    EXPECT_FALSE(to_string(condition).empty());
  }
}

// TX byte strings sent by the working 1302/1402 drivers (docs/protocols.md §1.2.4; ILD1402
// p.43-52).
TEST(Ild1Commands, FramesMatchTheManualAndDrivers) {
  EXPECT_EQ(encode_ild1_command(Ild1Command::kGetInfo),
            (Bytes{0x2B, 0x2B, 0x2B, 0x0D, 0x49, 0x4C, 0x44, 0x31, 0x20, 0x49, 0x00, 0x02}));
  EXPECT_EQ(encode_ild1_set_output_channel(Ild1OutputChannel::kDigitalRs422),
            (Bytes{0x2B, 0x2B, 0x2B, 0x0D, 0x49, 0x4C, 0x44, 0x31, 0x20, 0x90, 0x00, 0x03, 0x00,
                   0x00, 0x00, 0x01}));
  EXPECT_EQ(encode_ild1_set_averaging(Ild1AveragingType::kMoving, 64),
            (Bytes{0x2B, 0x2B, 0x2B, 0x0D, 0x49, 0x4C, 0x44, 0x31, 0x20, 0x7F,
                   0x00, 0x04, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x40}));
  EXPECT_EQ(encode_ild1_command(Ild1Command::kDataOutputOn),
            (Bytes{0x2B, 0x2B, 0x2B, 0x0D, 0x49, 0x4C, 0x44, 0x31, 0x20, 0x77, 0x00, 0x02}));
  // SET_BAUDRATE code 0x2080, parameter 4 = 9600 (p.56); written out by hand.
  EXPECT_EQ(encode_ild1_set_baudrate(Ild1Baud::k9600),
            (Bytes{0x2B, 0x2B, 0x2B, 0x0D, 0x49, 0x4C, 0x44, 0x31, 0x20, 0x80, 0x00, 0x03, 0x00,
                   0x00, 0x00, 0x04}));
}

// p.51: moving average N = 1..128; median N in {3,5,7,9}.
TEST(Ild1Commands, AveragingCountIsChecked) {
  EXPECT_NO_THROW(encode_ild1_set_averaging(Ild1AveragingType::kMoving, 1));
  EXPECT_NO_THROW(encode_ild1_set_averaging(Ild1AveragingType::kMoving, 128));
  EXPECT_THROW(encode_ild1_set_averaging(Ild1AveragingType::kMoving, 0), std::invalid_argument);
  EXPECT_THROW(encode_ild1_set_averaging(Ild1AveragingType::kMoving, 129), std::invalid_argument);
  EXPECT_THROW(encode_ild1_set_averaging(Ild1AveragingType::kMedian, 4), std::invalid_argument);
  EXPECT_NO_THROW(encode_ild1_set_averaging(Ild1AveragingType::kMedian, 9));
}

// Replies seen from real sensors: SET_AV and DAT_OUT_ON acknowledgements (MDU 1402 driver).
TEST(Ild1Replies, AcknowledgementsFromRealSensors) {
  Ild1ReplyParser parser;
  const auto items =
      parse_replies({0x49, 0x4C, 0x44, 0x31, 0xA0, 0x7F, 0x00, 0x02, 0x20, 0x20, 0x0D, 0x0A,
                     0x49, 0x4C, 0x44, 0x31, 0xA0, 0x77, 0x00, 0x02, 0x20, 0x20, 0x0D, 0x0A},
                    parser);
  ASSERT_EQ(items.size(), 2u);
  const auto& av = std::get<Ild1Reply>(items[0]);
  EXPECT_EQ(av.command, static_cast<std::uint16_t>(Ild1Command::kSetAveraging));
  EXPECT_FALSE(av.error);
  EXPECT_TRUE(av.data.empty());
  EXPECT_EQ(std::get<Ild1Reply>(items[1]).command,
            static_cast<std::uint16_t>(Ild1Command::kDataOutputOn));
  EXPECT_EQ(parser.skipped_bytes(), 0u);
}

// Error reply: command | 0xC000, length 3, one code word (docs/protocols.md §1.2.3); every code.
TEST(Ild1Replies, EveryErrorCode) {
  const std::pair<std::uint8_t, Ild1ErrorCode> codes[] = {
      {1, Ild1ErrorCode::kCommandUnknown},   {2, Ild1ErrorCode::kIncorrectParameterValue},
      {3, Ild1ErrorCode::kInvalidParameter}, {4, Ild1ErrorCode::kTimeout},
      {5, Ild1ErrorCode::kCommandFailed},    {6, Ild1ErrorCode::kAveragingWarning},
      {7, Ild1ErrorCode::kUnrecognised},     {0, Ild1ErrorCode::kUnrecognised},
  };
  for (const auto& [code, expected] : codes) {
    Ild1ReplyParser parser;
    const auto items = parse_replies({0x49, 0x4C, 0x44, 0x31, 0xE0, 0x7F, 0x00, 0x03, 0x00, 0x00,
                                      0x00, code, 0x20, 0x20, 0x0D, 0x0A},
                                     parser);
    ASSERT_EQ(items.size(), 1u);
    const auto& reply = std::get<Ild1Reply>(items[0]);
    EXPECT_EQ(reply.command, 0x207F);
    ASSERT_TRUE(reply.error);
    EXPECT_EQ(*reply.error, expected) << int{code};
    EXPECT_FALSE(to_string(*reply.error).empty());
  }
}

// A GET_INFO-style reply with data words, preceded by stream bytes the parser must skip.
TEST(Ild1Replies, DataWordsAfterSkippedStreamBytes) {
  Ild1ReplyParser parser;
  const auto items = parse_replies({0x90, 0x33, 0x49, 0x4C, 0x49, 0x4C, 0x44, 0x31, 0xA0, 0x49,
                                    0x00, 0x03, 0x41, 0x2F, 0x4E, 0x3A, 0x20, 0x20, 0x0D, 0x0A},
                                   parser);
  ASSERT_EQ(items.size(), 1u);
  const auto& info = std::get<Ild1Reply>(items[0]);
  EXPECT_EQ(info.command, 0x2049);
  ASSERT_EQ(info.data.size(), 1u);
  EXPECT_EQ(info.data[0], 0x412F4E3Au);  // "A/N:"
  EXPECT_EQ(parser.skipped_bytes(), 4u);
}

TEST(Ild1Replies, EveryFaultIsReported) {
  struct Case {
    Bytes bytes;
    Ild1ReplyFault fault;
  };
  const Case cases[] = {
      {{0x49, 0x4C, 0x44, 0x31, 0x20, 0x7F, 0x00, 0x02}, Ild1ReplyFault::kNotAReply},
      {{0x49, 0x4C, 0x44, 0x31, 0xA0, 0x7F, 0x00, 0x01}, Ild1ReplyFault::kBadLength},
      {{0x49, 0x4C, 0x44, 0x31, 0xA0, 0x7F, 0x04, 0x01}, Ild1ReplyFault::kBadLength},
      {{0x49, 0x4C, 0x44, 0x31, 0xE0, 0x7F, 0x00, 0x02}, Ild1ReplyFault::kBadErrorLength},
      {{0x49, 0x4C, 0x44, 0x31, 0xA0, 0x7F, 0x00, 0x02, 0x20, 0x20, 0x0A},
       Ild1ReplyFault::kBadConclusion},
  };
  for (const auto& c : cases) {
    Ild1ReplyParser parser;
    const auto items = parse_replies(c.bytes, parser);
    ASSERT_EQ(items.size(), 1u);
    EXPECT_EQ(std::get<Ild1ReplyFault>(items[0]), c.fault);
  }
}

}  // namespace
}  // namespace lf::hw
