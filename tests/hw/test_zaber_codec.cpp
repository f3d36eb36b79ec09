// Zaber ASCII codec. Message syntax from https://www.zaber.com/articles/ascii-protocol (reply
// example "@01 0 OK IDLE -- 0"); checksum rule from the Zaber ASCII manual as restated in
// docs/protocols.md §4 (test vectors "/1 0 get pos:AD", "@01 0 OK IDLE -- 0:8D"). Other
// checksums here were summed by hand: 256 - (byte sum mod 256).
#include <gtest/gtest.h>

#include <random>

#include "lf/hw/zaber_ascii.h"

namespace lf::hw {
namespace {

TEST(ZaberAscii, ChecksumVectors) {
  EXPECT_EQ(zaber_checksum("1 0 get pos"), 0xAD);
  EXPECT_EQ(zaber_checksum("01 0 OK IDLE -- 0"), 0x8D);
}

TEST(ZaberAscii, CommandLines) {
  EXPECT_EQ(encode_zaber_get_position(1, 0), "/1 0 get pos:AD\n");
  EXPECT_EQ(encode_zaber_move_absolute(1, 1, 12345), "/1 1 move abs 12345:32\n");
  EXPECT_EQ(encode_zaber_command(1, 1, "move rel -5", false), "/1 1 move rel -5\n");
  EXPECT_THROW(encode_zaber_command(1, 1, "move abs 1:00"), std::invalid_argument);
  EXPECT_THROW(encode_zaber_command(1, 1, "stop\n"), std::invalid_argument);
}

TEST(ZaberAscii, ArticleReplyWithAndWithoutChecksum) {
  for (const std::string_view line : {"@01 0 OK IDLE -- 0", "@01 0 OK IDLE -- 0:8D"}) {
    const auto m = parse_zaber_line(line);
    const auto& r = std::get<ZaberReply>(m);
    EXPECT_EQ(r.device, 1);
    EXPECT_EQ(r.axis, 0);
    EXPECT_TRUE(r.accepted);
    EXPECT_FALSE(r.busy);
    EXPECT_EQ(r.warning, ZaberWarning::kNone);
    EXPECT_EQ(r.severity, ZaberFlagSeverity::kNone);
    EXPECT_EQ(r.data, "0");
  }
}

TEST(ZaberAscii, BusyWithWarningFlag) {
  const auto r = std::get<ZaberReply>(parse_zaber_line("@01 1 OK BUSY WR 0:18"));
  EXPECT_TRUE(r.busy);
  EXPECT_EQ(r.warning, ZaberWarning::kNoReferencePosition);
  EXPECT_EQ(r.severity, ZaberFlagSeverity::kWarning);
}

TEST(ZaberAscii, RejectionWithMessageId) {
  const auto r = std::get<ZaberReply>(parse_zaber_line("@01 1 RJ IDLE -- BADDATA:D9"));
  EXPECT_FALSE(r.accepted);
  ASSERT_TRUE(r.rejection);
  EXPECT_EQ(*r.rejection, ZaberRejection::kBadData);
  const auto with_id = std::get<ZaberReply>(parse_zaber_line("@02 1 7 OK IDLE -- 42"));
  EXPECT_EQ(with_id.message_id, 7);
  EXPECT_EQ(with_id.data, "42");
}

// Every reject reason listed in docs/protocols.md §4.
TEST(ZaberAscii, EveryRejection) {
  const std::pair<std::string_view, ZaberRejection> cases[] = {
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
      {"SOMETHINGELSE", ZaberRejection::kUnrecognised},
  };
  for (const auto& [text, expected] : cases) EXPECT_EQ(parse_zaber_rejection(text), expected);
}

// Every warning flag of the zaber-motion WarningFlags list, with its severity letter.
TEST(ZaberAscii, EveryWarningFlag) {
  const std::pair<std::string_view, ZaberWarning> cases[] = {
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
      {"WX", ZaberWarning::kUnrecognised},
  };
  for (const auto& [flag, expected] : cases) {
    EXPECT_EQ(parse_zaber_warning(flag), expected) << flag;
    const auto severity = flag[0] == 'F'   ? ZaberFlagSeverity::kFault
                          : flag[0] == 'W' ? ZaberFlagSeverity::kWarning
                                           : ZaberFlagSeverity::kNotice;
    EXPECT_EQ(zaber_flag_severity(flag), severity) << flag;
  }
}

TEST(ZaberAscii, InfoAndAlertLines) {
  const auto info = std::get<ZaberInfo>(parse_zaber_line("#01 0 COMMAND USAGE"));
  EXPECT_EQ(info.type, '#');
  const auto alert = std::get<ZaberInfo>(parse_zaber_line("!01 2 BUSY FF"));
  EXPECT_EQ(alert.type, '!');
  EXPECT_EQ(alert.text, "01 2 BUSY FF");
}

TEST(ZaberAscii, EveryFault) {
  EXPECT_EQ(std::get<ZaberLineFault>(parse_zaber_line("x01 0 OK IDLE -- 0")),
            ZaberLineFault::kUnknownType);
  EXPECT_EQ(std::get<ZaberLineFault>(parse_zaber_line("@01 0 OK IDLE -- 0:8E")),
            ZaberLineFault::kBadChecksum);
  EXPECT_EQ(std::get<ZaberLineFault>(parse_zaber_line("@01 0 OK IDLE")),
            ZaberLineFault::kMalformed);
  EXPECT_EQ(std::get<ZaberLineFault>(parse_zaber_line("@01 0 OK NAP -- 0")),
            ZaberLineFault::kMalformed);
  EXPECT_EQ(std::get<ZaberLineFault>(parse_zaber_line("@01 0 OK IDLE XYZ 0")),
            ZaberLineFault::kMalformed);
  ZaberLineParser parser;
  std::optional<ZaberMessage> last;
  for (std::size_t i = 0; i < 300; ++i) last = parser.feed('@');
  EXPECT_FALSE(last);
  last = parser.feed('\n');
  ASSERT_TRUE(last);
  EXPECT_EQ(std::get<ZaberLineFault>(*last), ZaberLineFault::kTooLong);
}

// 100000 reply lines, a known number corrupted (a changed character under a checksum, or an
// unknown type character); every corrupted line is reported once.
TEST(ZaberFuzz, CorruptedLinesAreReportedOnce) {
  std::mt19937_64 rng(115200);
  std::uniform_int_distribution<int> kind_dist(0, 3);
  std::uniform_int_distribution<int> pos_dist(0, 99999);
  ZaberLineParser parser;
  int expected_faults = 0;
  int faults = 0;
  int replies = 0;
  for (int i = 0; i < 100000; ++i) {
    const std::string body = "01 1 OK IDLE -- " + std::to_string(pos_dist(rng));
    char cc[4];
    std::snprintf(cc, sizeof cc, ":%02X", zaber_checksum(body));
    std::string line = "@" + body + cc + "\r\n";
    const int kind = kind_dist(rng);
    if (kind == 0) {
      line[17] = line[17] == '9' ? '0' : static_cast<char>(line[17] + 1);  // a data digit
      ++expected_faults;
    } else if (kind == 1) {
      line[0] = '$';
      ++expected_faults;
    }
    for (const char c : line) {
      if (auto m = parser.feed(static_cast<std::uint8_t>(c))) {
        (std::holds_alternative<ZaberLineFault>(*m) ? faults : replies)++;
      }
    }
  }
  EXPECT_EQ(faults, expected_faults);
  EXPECT_EQ(replies, 100000 - expected_faults);
  RecordProperty("zaber_faults", expected_faults);
}

TEST(ZaberFuzz, RandomBytesNeverCrash) {
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> byte_dist(0, 255);
  ZaberLineParser parser;
  int messages = 0;
  for (int i = 0; i < 400000; ++i) {
    if (parser.feed(static_cast<std::uint8_t>(byte_dist(rng)))) ++messages;
  }
  EXPECT_GT(messages, 0);
}

}  // namespace
}  // namespace lf::hw
