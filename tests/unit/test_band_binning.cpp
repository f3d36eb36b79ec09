#include <gtest/gtest.h>

#include "lf/sim/band_binning.h"

namespace lf::sim {
namespace {

TEST(BandBinning, AveragesAdjacentBandsPerPixel) {
  // 2 pixels x 5 bands, BIL: band b holds {10b + 1, 10b + 2}. Binning by 2 keeps 2 bands (the
  // fifth is dropped): means of bands 0-1 and 2-3, rounded to nearest.
  std::vector<std::uint16_t> in;
  for (int b = 0; b < 5; ++b) {
    in.push_back(static_cast<std::uint16_t>(10 * b + 1));
    in.push_back(static_cast<std::uint16_t>(10 * b + 2));
  }
  ASSERT_EQ(binned_band_count(5, 2), 2);
  std::vector<std::uint16_t> out(4);
  bin_bands(in, 2, 5, 2, out);
  // (1 + 11) / 2 = 6, (2 + 12) / 2 = 7, (21 + 31) / 2 = 26, (22 + 32) / 2 = 27.
  EXPECT_EQ(out, (std::vector<std::uint16_t>{6, 7, 26, 27}));
}

TEST(BandBinning, RoundsHalvesUp) {
  const std::vector<std::uint16_t> in = {1, 2};  // 1 pixel, 2 bands: mean 1.5
  std::vector<std::uint16_t> out(1);
  bin_bands(in, 1, 2, 2, out);
  EXPECT_EQ(out[0], 2);
}

TEST(BandBinning, WavelengthsAreTheGroupMeans) {
  EXPECT_EQ(binned_wavelengths_nm({400, 410, 420, 430, 440}, 2), (std::vector<double>{405, 425}));
}

}  // namespace
}  // namespace lf::sim
