// Robustness of the optoNCDT parsers: 100000 frames, valid ones mixed with corrupted ones whose
// number is known in advance; every corrupted frame must be reported exactly once.
#include <gtest/gtest.h>

#include <random>

#include "lf/hw/ild1_commands.h"
#include "lf/hw/ild1_value_stream.h"

namespace lf::hw {
namespace {

constexpr int kFrames = 100000;

TEST(Ild1Fuzz, ValueStreamCountsEveryDroppedByte) {
  std::mt19937_64 rng(1302);
  std::uniform_int_distribution<int> raw_dist(0, 16383);
  std::uniform_int_distribution<int> kind_dist(0, 9);
  Bytes bytes;
  std::vector<std::uint16_t> expected_values;
  int expected_faults = 0;
  bool last_was_lone_high = false;
  for (int i = 0; i < kFrames; ++i) {
    const auto raw = static_cast<std::uint16_t>(raw_dist(rng));
    const auto pair = encode_ild1_value(raw);
    int kind = kind_dist(rng);                      // 0: lone H, 1: lone L, else a whole value
    if (kind == 1 && last_was_lone_high) kind = 2;  // H then L would be a (valid) value
    if (kind == 0) {
      bytes.push_back(pair[0]);
      ++expected_faults;
    } else if (kind == 1) {
      bytes.push_back(pair[1]);
      ++expected_faults;
    } else {
      bytes.insert(bytes.end(), pair.begin(), pair.end());
      expected_values.push_back(raw);
    }
    last_was_lone_high = kind == 0;
  }
  Ild1ValueParser parser;
  std::vector<std::uint16_t> values;
  int faults = 0;
  auto take = [&](const std::optional<Ild1StreamItem>& item) {
    if (!item) return;
    if (item->raw) {
      values.push_back(*item->raw);
    } else {
      ++faults;
    }
  };
  for (const auto b : bytes) take(parser.feed(b));
  take(parser.flush());
  EXPECT_EQ(faults, expected_faults);
  EXPECT_EQ(values, expected_values);
  EXPECT_GT(expected_faults, 15000);  // the mix really contains corrupted frames
  RecordProperty("ild1_value_faults", expected_faults);
}

TEST(Ild1Fuzz, RandomBytesAreAllAccountedFor) {
  std::mt19937_64 rng(1402);
  std::uniform_int_distribution<int> byte_dist(0, 255);
  Ild1ValueParser values;
  Ild1ReplyParser replies;
  std::size_t value_count = 0;
  std::size_t fault_count = 0;
  const std::size_t n = 2 * kFrames;
  for (std::size_t i = 0; i < n; ++i) {
    const auto b = static_cast<std::uint8_t>(byte_dist(rng));
    if (auto item = values.feed(b)) (item->raw ? value_count : fault_count)++;
    (void)replies.feed(b);
  }
  if (values.flush()) ++fault_count;
  EXPECT_EQ(2 * value_count + fault_count, n);  // every byte is in a value or a reported fault
}

Bytes reply_frame(std::uint16_t command, const std::vector<std::uint32_t>& data) {
  Bytes out = {0x49, 0x4C, 0x44, 0x31};
  const std::uint32_t header = (static_cast<std::uint32_t>(command | 0x8000) << 16) |
                               static_cast<std::uint32_t>(data.size() + 2);
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(header >> s));
  for (const auto w : data) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(w >> s));
  }
  out.insert(out.end(), {0x20, 0x20, 0x0D, 0x0A});
  return out;
}

TEST(Ild1Fuzz, CorruptedRepliesAreReportedOnce) {
  std::mt19937_64 rng(1401);
  std::uniform_int_distribution<int> kind_dist(0, 4);
  std::uniform_int_distribution<int> words_dist(0, 6);
  // Data and garbage bytes never contain 'I' (0x49), so no false frame start can appear.
  std::uniform_int_distribution<int> safe_byte(0x4A, 0xFF);
  std::uniform_int_distribution<int> garbage_len(0, 3);
  Bytes bytes;
  int expected_faults = 0;
  int expected_replies = 0;
  for (int i = 0; i < kFrames; ++i) {
    for (int g = garbage_len(rng); g > 0; --g)
      bytes.push_back(static_cast<std::uint8_t>(safe_byte(rng)));
    std::vector<std::uint32_t> data(static_cast<std::size_t>(words_dist(rng)));
    for (auto& w : data) {
      w = 0;
      for (int k = 0; k < 4; ++k) w = (w << 8) | static_cast<std::uint32_t>(safe_byte(rng));
    }
    Bytes frame = reply_frame(0x2049, data);
    switch (kind_dist(rng)) {
      case 0:
        frame[4] &= 0x7F;
        ++expected_faults;
        break;  // reply bit cleared
      case 1:
        frame[frame.size() - 2] = 0x0B;
        ++expected_faults;
        break;  // CR corrupted
      case 2:
        frame[6] = 0x7F;
        ++expected_faults;
        break;  // length > 1024
      default:
        ++expected_replies;
        break;
    }
    bytes.insert(bytes.end(), frame.begin(), frame.end());
  }
  Ild1ReplyParser parser;
  int faults = 0;
  int replies = 0;
  for (const auto b : bytes) {
    if (auto item = parser.feed(b))
      (std::holds_alternative<Ild1ReplyFault>(*item) ? faults : replies)++;
  }
  EXPECT_EQ(faults, expected_faults);
  EXPECT_EQ(replies, expected_replies);
  RecordProperty("ild1_reply_faults", expected_faults);
}

}  // namespace
}  // namespace lf::hw
