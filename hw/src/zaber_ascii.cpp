#include "lf/hw/zaber_ascii.h"

#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace lf::hw {
namespace {

bool reserved(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u > 127 || c == '/' || c == '@' || c == '#' || c == '!' || c == ':' || c == '\\' ||
         c == '\r' || c == '\n';
}

std::vector<std::string_view> split_spaces(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && s[i] == ' ') ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ') ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

std::optional<int> parse_int(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<int> parse_hex_byte(std::string_view s) {
  if (s.size() != 2) return std::nullopt;
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + 2, v, 16);
  if (ec != std::errc{} || end != s.data() + 2) return std::nullopt;
  return v;
}

struct FlagName {
  std::string_view code;
  ZaberWarning warning;
};
constexpr FlagName kFlags[] = {
    {"--", ZaberWarning::kNone},
    {"FF", ZaberWarning::kCriticalSystemError},
    {"FN", ZaberWarning::kPeripheralNotSupported},
    {"FZ", ZaberWarning::kPeripheralInactive},
    {"FH", ZaberWarning::kHardwareEmergencyStop},
    {"FV", ZaberWarning::kOverUnderVoltage},
    {"FO", ZaberWarning::kDriverDisabled},
    {"FC", ZaberWarning::kCurrentInrush},
    {"FM", ZaberWarning::kMotorTemperature},
    {"FD", ZaberWarning::kDriverDisabledOld},
    {"FQ", ZaberWarning::kEncoderError},
    {"FI", ZaberWarning::kIndexError},
    {"FA", ZaberWarning::kAnalogEncoderSync},
    {"FR", ZaberWarning::kOverdriveLimit},
    {"FS", ZaberWarning::kStalledAndStopped},
    {"FB", ZaberWarning::kStreamBounds},
    {"FP", ZaberWarning::kInterpolatedPathDeviation},
    {"FE", ZaberWarning::kLimitError},
    {"FT", ZaberWarning::kExcessiveTwist},
    {"WL", ZaberWarning::kUnexpectedLimitTrigger},
    {"WV", ZaberWarning::kVoltageOutOfRange},
    {"WT", ZaberWarning::kControllerTemperatureHigh},
    {"WS", ZaberWarning::kStalledWithRecovery},
    {"WM", ZaberWarning::kDisplacedWhenStationary},
    {"WP", ZaberWarning::kInvalidCalibrationType},
    {"WR", ZaberWarning::kNoReferencePosition},
    {"WH", ZaberWarning::kDeviceNotHomed},
    {"NC", ZaberWarning::kManualControl},
    {"NI", ZaberWarning::kMovementInterrupted},
    {"ND", ZaberWarning::kStreamDiscontinuity},
    {"NR", ZaberWarning::kValueRounded},
    {"NT", ZaberWarning::kValueTruncated},
    {"NU", ZaberWarning::kSettingUpdatePending},
    {"NJ", ZaberWarning::kJoystickCalibrating},
    {"NB", ZaberWarning::kFirmwareUpdateMode},
};

struct RejectionName {
  std::string_view text;
  ZaberRejection rejection;
};
constexpr RejectionName kRejections[] = {
    {"BADCOMMAND", ZaberRejection::kBadCommand},
    {"BADDATA", ZaberRejection::kBadData},
    {"BADAXIS", ZaberRejection::kBadAxis},
    {"AGAIN", ZaberRejection::kAgain},
    {"PARKED", ZaberRejection::kParked},
    {"STATUSBUSY", ZaberRejection::kStatusBusy},
    {"DEVICEONLY", ZaberRejection::kDeviceOnly},
    {"NOACCESS", ZaberRejection::kNoAccess},
    {"BADMESSAGEID", ZaberRejection::kBadMessageId},
    {"DRIVERDISABLED", ZaberRejection::kDriverDisabled},
    {"INACTIVE", ZaberRejection::kInactive},
    {"NOTSUPPORTED", ZaberRejection::kNotSupported},
};

}  // namespace

std::uint8_t zaber_checksum(std::string_view body) {
  unsigned sum = 0;
  for (const char c : body) sum += static_cast<unsigned char>(c);
  return static_cast<std::uint8_t>((256u - (sum & 0xFFu)) & 0xFFu);
}

std::string encode_zaber_command(int device, int axis, std::string_view command,
                                 bool with_checksum) {
  for (const char c : command) {
    if (reserved(c)) {
      throw std::invalid_argument("Zaber: command '" + std::string(command) +
                                  "' contains a reserved character");
    }
  }
  std::string body = std::to_string(device) + " " + std::to_string(axis) + " ";
  body += command;
  std::string line = "/" + body;
  if (with_checksum) {
    char cc[4];
    std::snprintf(cc, sizeof cc, ":%02X", zaber_checksum(body));
    line += cc;
  }
  return line + "\n";
}

std::string encode_zaber_move_absolute(int device, int axis, std::int64_t position_microsteps) {
  return encode_zaber_command(device, axis, "move abs " + std::to_string(position_microsteps));
}
std::string encode_zaber_move_relative(int device, int axis, std::int64_t delta_microsteps) {
  return encode_zaber_command(device, axis, "move rel " + std::to_string(delta_microsteps));
}
std::string encode_zaber_get_position(int device, int axis) {
  return encode_zaber_command(device, axis, "get pos");
}

ZaberFlagSeverity zaber_flag_severity(std::string_view flag) {
  if (flag.size() != 2) return ZaberFlagSeverity::kNone;
  switch (flag[0]) {
    case 'F':
      return ZaberFlagSeverity::kFault;
    case 'W':
      return ZaberFlagSeverity::kWarning;
    case 'N':
      return ZaberFlagSeverity::kNotice;
    default:
      return ZaberFlagSeverity::kNone;
  }
}

std::optional<ZaberWarning> parse_zaber_warning(std::string_view flag) {
  if (flag.size() != 2) return std::nullopt;
  for (const auto& f : kFlags) {
    if (f.code == flag) return f.warning;
  }
  return ZaberWarning::kUnrecognised;
}

ZaberRejection parse_zaber_rejection(std::string_view data) {
  for (const auto& r : kRejections) {
    if (r.text == data) return r.rejection;
  }
  return ZaberRejection::kUnrecognised;
}

std::string_view to_string(ZaberLineFault fault) {
  switch (fault) {
    case ZaberLineFault::kUnknownType:
      return "line does not start with @, # or !";
    case ZaberLineFault::kBadChecksum:
      return "checksum mismatch";
    case ZaberLineFault::kMalformed:
      return "malformed reply";
    case ZaberLineFault::kTooLong:
      return "line too long";
  }
  return "unknown fault";
}

ZaberMessage parse_zaber_line(std::string_view line) {
  if (line.empty() || (line[0] != '@' && line[0] != '#' && line[0] != '!')) {
    return ZaberLineFault::kUnknownType;
  }
  const char type = line[0];
  std::string_view body = line.substr(1);
  if (const auto colon = body.find(':'); colon != std::string_view::npos) {
    const auto cc = parse_hex_byte(body.substr(colon + 1));
    if (!cc) return ZaberLineFault::kMalformed;
    body = body.substr(0, colon);
    if (*cc != zaber_checksum(body)) return ZaberLineFault::kBadChecksum;
  }
  if (type != '@') return ZaberInfo{type, std::string(body)};
  const auto fields = split_spaces(body);
  // device axis [id] OK|RJ BUSY|IDLE flag data...
  if (fields.size() < 5) return ZaberLineFault::kMalformed;
  ZaberReply r;
  const auto device = parse_int(fields[0]);
  const auto axis = parse_int(fields[1]);
  if (!device || !axis || fields[0].size() != 2) return ZaberLineFault::kMalformed;
  r.device = *device;
  r.axis = *axis;
  std::size_t i = 2;
  if (const auto id = parse_int(fields[2])) {
    r.message_id = *id;
    ++i;
  }
  if (fields.size() < i + 3) return ZaberLineFault::kMalformed;
  if (fields[i] == "OK") {
    r.accepted = true;
  } else if (fields[i] != "RJ") {
    return ZaberLineFault::kMalformed;
  }
  if (fields[i + 1] == "BUSY") {
    r.busy = true;
  } else if (fields[i + 1] != "IDLE") {
    return ZaberLineFault::kMalformed;
  }
  const auto warning = parse_zaber_warning(fields[i + 2]);
  if (!warning) return ZaberLineFault::kMalformed;
  r.warning_flag = std::string(fields[i + 2]);
  r.warning = *warning;
  r.severity = zaber_flag_severity(fields[i + 2]);
  for (std::size_t k = i + 3; k < fields.size(); ++k) {
    if (!r.data.empty()) r.data += ' ';
    r.data += fields[k];
  }
  if (!r.accepted) r.rejection = parse_zaber_rejection(r.data);
  return r;
}

std::optional<ZaberMessage> ZaberLineParser::feed(std::uint8_t byte) {
  if (byte == '\r' || byte == '\n') {
    if (overflow_) {
      overflow_ = false;
      line_.clear();
      return ZaberLineFault::kTooLong;
    }
    if (line_.empty()) return std::nullopt;
    auto message = parse_zaber_line(line_);
    line_.clear();
    return message;
  }
  if (overflow_) return std::nullopt;
  if (line_.size() == kMaxLine) {
    overflow_ = true;
    line_.clear();
    return std::nullopt;
  }
  line_.push_back(static_cast<char>(byte));
  return std::nullopt;
}

}  // namespace lf::hw
