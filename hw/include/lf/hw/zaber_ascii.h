#pragma once
// Zaber ASCII protocol (Zaber "ASCII protocol" article and wiki; checksum and reserved
// characters as in docs/protocols.md §4). 115200 baud 8N1, one text line per message.
//   command: /[device] [axis] <command> [data][:CC]\n
//   reply:   @<device 2 digits> <axis> [id] <OK|RJ> <BUSY|IDLE> <warning flag> <data>[:CC]\r\n
// CC = two's complement of the byte sum (mod 256) of everything between the type character and
// the colon.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace lf::hw {

/// Two's-complement LRC over `body` (the message without its type character and checksum).
std::uint8_t zaber_checksum(std::string_view body);

/// A command line including the newline. Throws std::invalid_argument if `command` holds a
/// reserved character (/ @ # ! : \ CR LF or a byte above 127).
std::string encode_zaber_command(int device, int axis, std::string_view command,
                                 bool with_checksum = true);
std::string encode_zaber_move_absolute(int device, int axis, std::int64_t position_microsteps);
std::string encode_zaber_move_relative(int device, int axis, std::int64_t delta_microsteps);
std::string encode_zaber_get_position(int device, int axis);

/// Severity of a warning flag: the first letter (F fault, W warning, N notice).
enum class ZaberFlagSeverity : std::uint8_t { kNone = 0, kNotice = 1, kWarning = 2, kFault = 3 };

/// The highest-precedence warning flag shown in a reply (zaber-motion WarningFlags).
enum class ZaberWarning : std::uint8_t {
  kNone,
  kCriticalSystemError,
  kPeripheralNotSupported,
  kPeripheralInactive,
  kHardwareEmergencyStop,
  kOverUnderVoltage,
  kDriverDisabled,
  kCurrentInrush,
  kMotorTemperature,
  kDriverDisabledOld,
  kEncoderError,
  kIndexError,
  kAnalogEncoderSync,
  kOverdriveLimit,
  kStalledAndStopped,
  kStreamBounds,
  kInterpolatedPathDeviation,
  kLimitError,
  kExcessiveTwist,
  kUnexpectedLimitTrigger,
  kVoltageOutOfRange,
  kControllerTemperatureHigh,
  kStalledWithRecovery,
  kDisplacedWhenStationary,
  kInvalidCalibrationType,
  kNoReferencePosition,
  kDeviceNotHomed,
  kManualControl,
  kMovementInterrupted,
  kStreamDiscontinuity,
  kValueRounded,
  kValueTruncated,
  kSettingUpdatePending,
  kJoystickCalibrating,
  kFirmwareUpdateMode,
  kUnrecognised,  ///< a two-letter flag not in the table (severity still from the letter)
};
/// nullopt when `flag` is not two characters.
std::optional<ZaberWarning> parse_zaber_warning(std::string_view flag);
ZaberFlagSeverity zaber_flag_severity(std::string_view flag);

/// Reasons in the data field of an RJ reply.
enum class ZaberRejection : std::uint8_t {
  kBadCommand,
  kBadData,
  kBadAxis,
  kAgain,
  kParked,
  kStatusBusy,
  kDeviceOnly,
  kNoAccess,
  kBadMessageId,
  kDriverDisabled,
  kInactive,
  kNotSupported,
  kUnrecognised,
};
ZaberRejection parse_zaber_rejection(std::string_view data);

struct ZaberReply {
  int device = 0;
  int axis = 0;
  std::optional<int> message_id;
  bool accepted = false;     ///< OK (true) or RJ
  bool busy = false;         ///< BUSY (true) or IDLE
  std::string warning_flag;  ///< "--" when none
  ZaberWarning warning = ZaberWarning::kNone;
  ZaberFlagSeverity severity = ZaberFlagSeverity::kNone;
  std::string data;
  std::optional<ZaberRejection> rejection;  ///< set when !accepted
};

/// Info (#) and alert (!) messages are passed on as text.
struct ZaberInfo {
  char type = '#';
  std::string text;  ///< everything after the type character, checksum removed
};

enum class ZaberLineFault : std::uint8_t {
  kUnknownType = 0,  ///< first character not @ # ! (empty lines between CR and LF are skipped)
  kBadChecksum = 1,
  kMalformed = 2,  ///< wrong fields in a reply
  kTooLong = 3,    ///< no terminator within kMaxLine characters (the line is dropped)
};
std::string_view to_string(ZaberLineFault fault);

using ZaberMessage = std::variant<ZaberReply, ZaberInfo, ZaberLineFault>;

/// Parses one line (no terminator). Never throws.
ZaberMessage parse_zaber_line(std::string_view line);

/// Splits a byte stream into lines at CR/LF and parses them; never throws.
class ZaberLineParser {
 public:
  static constexpr std::size_t kMaxLine = 256;
  std::optional<ZaberMessage> feed(std::uint8_t byte);

 private:
  std::string line_;
  bool overflow_ = false;
};

}  // namespace lf::hw
