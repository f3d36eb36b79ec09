#pragma once
// optoNCDT 1302/1402 "ILD1" command and reply frames (ILD1402 manual §8, p.43-67; reply and
// error layout as in docs/protocols.md §1.2.2-1.2.4). Words are 32-bit, sent MSB first.
//   command: 2B 2B 2B 0D | 49 4C 44 31 | CC CC LL LL | data words     (LL = data words + 2)
//   reply:                 49 4C 44 31 | CC|80 CC LL LL | data words | 20 20 0D 0A
//   error:   as a reply with CC|C0, LL = 3 and one data word holding the error code.
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "lf/hw/serial_port.h"

namespace lf::hw {

/// Command codes (word 2, high half) from the ILD1402 command table (p.44).
enum class Ild1Command : std::uint16_t {
  kGetInfo = 0x2049,
  kSetAveraging = 0x207F,
  kDataOutputOff = 0x2076,
  kDataOutputOn = 0x2077,
  kSetOutputMode = 0x20F4,
  kSetOutputChannel = 0x2090,
  kSetBaudrate = 0x2080,
  kLaserOff = 0x2086,
  kLaserOn = 0x2087,
  kAsciiOutput = 0x2088,
};

enum class Ild1AveragingType : std::uint32_t {
  kMoving = 0,  ///< N = 1..128 (p.51)
  kMedian = 1,  ///< N in {3, 5, 7, 9}; the type code 1 is unverified (docs/protocols.md §9)
};
/// SET_BAUDRATE parameter (p.56); the reply still comes at the old rate.
enum class Ild1Baud : std::uint32_t { k115200 = 0, k57600 = 1, k38400 = 2, k19200 = 3, k9600 = 4 };
enum class Ild1OutputChannel : std::uint32_t { kAnalog = 0, kDigitalRs422 = 1 };  // p.52
enum class Ild1OutputMode : std::uint32_t { kContinuous = 0, kTimeBased = 1, kTriggered = 2 };

/// A full command frame; `params` are the data words.
Bytes encode_ild1_command(Ild1Command command, std::span<const std::uint32_t> params = {});
/// SET_AV; throws std::invalid_argument when `count` is not allowed for `type`.
Bytes encode_ild1_set_averaging(Ild1AveragingType type, int count);
Bytes encode_ild1_set_baudrate(Ild1Baud baud);
Bytes encode_ild1_set_output_channel(Ild1OutputChannel channel);
Bytes encode_ild1_set_output_mode(Ild1OutputMode mode);
Bytes encode_ild1_ascii_output(bool ascii);

/// Error codes of an error reply (ILD22xx manual p.48, same protocol family).
enum class Ild1ErrorCode : std::uint8_t {
  kCommandUnknown = 1,
  kIncorrectParameterValue = 2,
  kInvalidParameter = 3,
  kTimeout = 4,
  kCommandFailed = 5,
  kAveragingWarning = 6,
  kUnrecognised = 255,  ///< a code outside the table (the raw word is in Ild1Reply::data)
};
std::string_view to_string(Ild1ErrorCode code);

struct Ild1Reply {
  std::uint16_t command = 0;  ///< with the reply/error bits cleared
  std::optional<Ild1ErrorCode> error;
  std::vector<std::uint32_t> data;  ///< the data words (for an error: the code word)
};

/// Why a started reply frame was dropped.
enum class Ild1ReplyFault : std::uint8_t {
  kNotAReply = 0,       ///< bit 31 of the command word clear
  kBadLength = 1,       ///< package length below 2 or above kMaxReplyWords
  kBadErrorLength = 2,  ///< error bit set but length is not 3
  kBadConclusion = 3,   ///< the frame did not end with 20 20 0D 0A
};
std::string_view to_string(Ild1ReplyFault fault);

using Ild1ReplyItem = std::variant<Ild1Reply, Ild1ReplyFault>;

/// Finds reply frames in a byte stream. Bytes before an "ILD1" start are skipped (counted);
/// every frame that starts but is malformed is reported once; never throws.
class Ild1ReplyParser {
 public:
  static constexpr std::uint16_t kMaxReplyWords = 1024;
  std::optional<Ild1ReplyItem> feed(std::uint8_t byte);
  std::uint64_t skipped_bytes() const { return skipped_bytes_; }

 private:
  enum class State : std::uint8_t { kSync, kHeader, kData, kConclusion };
  std::optional<Ild1ReplyItem> fail(Ild1ReplyFault fault);
  void sync(std::uint8_t byte);

  State state_ = State::kSync;
  std::size_t matched_ = 0;  ///< bytes of the current part received so far
  std::uint32_t word_ = 0;   ///< word being assembled (MSB first)
  std::uint16_t data_words_ = 0;
  Ild1Reply reply_;
  std::uint64_t skipped_bytes_ = 0;
};

}  // namespace lf::hw
