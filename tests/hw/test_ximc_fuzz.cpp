// Robustness of the XIMC reply parser: 100000 replies, a known number of them corrupted in the
// payload or CRC, with zero padding between them; every corrupted one is reported once.
#include <gtest/gtest.h>

#include <random>

#include "lf/hw/ximc_replies.h"

namespace lf::hw {
namespace {

constexpr int kFrames = 100000;

TEST(XimcFuzz, CorruptedRepliesAreReportedOnce) {
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<int> byte_dist(0, 255);
  std::uniform_int_distribution<int> kind_dist(0, 3);
  std::uniform_int_distribution<int> pad_dist(0, 2);
  const std::string_view names[] = {"gpos", "gets", "gmov", "gser", "gfwv", "move", "errd"};
  std::uniform_int_distribution<std::size_t> name_dist(0, std::size(names) - 1);
  Bytes bytes;
  int expected_faults = 0;
  int expected_good = 0;
  for (int i = 0; i < kFrames; ++i) {
    for (int p = pad_dist(rng); p > 0; --p) bytes.push_back(0);
    const auto name = names[name_dist(rng)];
    const std::size_t payload_size = *ximc_reply_payload_size(ximc_name(name));
    Bytes payload(payload_size);
    for (auto& b : payload) b = static_cast<std::uint8_t>(byte_dist(rng));
    const std::uint16_t crc = ximc_crc16(payload);
    Bytes frame(name.begin(), name.end());
    frame.insert(frame.end(), payload.begin(), payload.end());
    if (payload_size > 0) {
      frame.push_back(static_cast<std::uint8_t>(crc));
      frame.push_back(static_cast<std::uint8_t>(crc >> 8));
      const int kind = kind_dist(rng);
      if (kind == 0) {  // one payload byte changed: CRC-16 detects every single-byte error
        std::uniform_int_distribution<std::size_t> at(4, 4 + payload_size - 1);
        frame[at(rng)] ^= static_cast<std::uint8_t>(1 + byte_dist(rng) % 255);
        ++expected_faults;
      } else if (kind == 1) {  // CRC byte changed
        frame[frame.size() - 1 - static_cast<std::size_t>(byte_dist(rng) % 2)] ^= 0x5A;
        ++expected_faults;
      } else {
        ++expected_good;
      }
    } else {
      ++expected_good;
    }
    bytes.insert(bytes.end(), frame.begin(), frame.end());
  }
  XimcReplyParser parser;
  int faults = 0;
  int good = 0;
  for (const auto b : bytes) {
    if (auto r = parser.feed(b)) (std::holds_alternative<XimcReplyFault>(*r) ? faults : good)++;
  }
  EXPECT_EQ(faults, expected_faults);
  EXPECT_EQ(good, expected_good);
  EXPECT_GT(expected_faults, 30000);
  RecordProperty("ximc_faults", expected_faults);
}

TEST(XimcFuzz, RandomBytesNeverCrash) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> byte_dist(0, 255);
  XimcReplyParser parser;
  std::size_t items = 0;
  for (int i = 0; i < 4 * kFrames; ++i) {
    if (parser.feed(static_cast<std::uint8_t>(byte_dist(rng)))) ++items;
  }
  // Random bytes almost never name a reply: nearly every 4 non-zero bytes are one fault.
  EXPECT_GT(items, static_cast<std::size_t>(kFrames) * 9 / 10);
}

}  // namespace
}  // namespace lf::hw
