// From a BIL camera line to focus samples: band selection (equation 11), the focus window and the
// per-line normalisation, by hand.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "lf/core/focus_line.h"
#include "lf/core/input_error.h"

namespace lf {
namespace {

// 4 pixels x 3 bands, BIL: band 0 = 100 200 300 400, band 1 = 10 20 30 40, band 2 = 1 2 3 4.
const std::vector<std::uint16_t> kBil = {100, 200, 300, 400, 10, 20, 30, 40, 1, 2, 3, 4};

TEST(FocusLine, LuminanceOfThreeBandsInTheWindow) {
  BandSelection b;
  b.red_band = 0;
  b.green_band = 1;
  b.blue_band = 2;
  const FocusLineExtractor e(4, 3, b, {1, 3}, false);
  std::vector<double> out(2);
  e.extract(kBil, out);
  // 0.299 * 200 + 0.587 * 20 + 0.114 * 2 = 71.768; pixel 2 is 1.5 times that.
  EXPECT_NEAR(out[0], 71.768, 1e-12);
  EXPECT_NEAR(out[1], 107.652, 1e-12);
}

TEST(FocusLine, OneBandNormalisedByTheWholeLinesMean) {
  BandSelection b;
  b.kind = BandSelection::Kind::kSingle;
  b.band = 1;
  const FocusLineExtractor e(4, 3, b, {2, 4}, true);
  std::vector<double> out(2);
  e.extract(kBil, out);
  // The line's mean is 25 (all four pixels, not just the window's).
  EXPECT_DOUBLE_EQ(out[0], 30.0 / 25.0);
  EXPECT_DOUBLE_EQ(out[1], 40.0 / 25.0);
}

TEST(FocusLine, RejectsBandsAndWindowsOutsideTheLine) {
  BandSelection b;  // defaults: bands 54, 40, 11 of 160
  EXPECT_THROW(FocusLineExtractor(4, 3, b, {0, 2}, true), std::invalid_argument);
  b.kind = BandSelection::Kind::kSingle;
  b.band = 0;
  EXPECT_THROW(FocusLineExtractor(4, 3, b, {2, 5}, true), std::invalid_argument);
  const FocusLineExtractor e(4, 3, b, {0, 2}, true);
  std::vector<double> wrong(3);
  EXPECT_THROW(e.extract(kBil, wrong), std::invalid_argument);
}

TEST(FocusLine, ParsesWindows) {
  const FocusWindowPx w = parse_focus_window("700:900");
  EXPECT_EQ(w.first_px, 700);
  EXPECT_EQ(w.end_px, 900);
  EXPECT_DOUBLE_EQ(w.centre_px(), 799.5);
  EXPECT_THROW(parse_focus_window("900:700"), InputError);
  EXPECT_THROW(parse_focus_window("7x:9"), InputError);
  EXPECT_THROW(parse_focus_window("700"), InputError);
}

}  // namespace
}  // namespace lf
