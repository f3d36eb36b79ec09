#include "lf/sim/band_binning.h"

#include <stdexcept>

namespace lf::sim {

void bin_bands(std::span<const std::uint16_t> in_bil, int pixels, int bands, int k,
               std::span<std::uint16_t> out_bil) {
  const int out_bands = binned_band_count(bands, k);
  const auto np = static_cast<std::size_t>(pixels);
  if (in_bil.size() != np * static_cast<std::size_t>(bands) ||
      out_bil.size() != np * static_cast<std::size_t>(out_bands)) {
    throw std::invalid_argument("bin_bands: line sizes do not match pixels x bands");
  }
  for (int b = 0; b < out_bands; ++b) {
    for (std::size_t p = 0; p < np; ++p) {
      std::uint32_t sum = 0;
      for (int i = 0; i < k; ++i) sum += in_bil[static_cast<std::size_t>(b * k + i) * np + p];
      // Rounded to nearest: (sum + k/2) / k.
      out_bil[static_cast<std::size_t>(b) * np + p] =
          static_cast<std::uint16_t>((sum + static_cast<std::uint32_t>(k) / 2) /
                                     static_cast<std::uint32_t>(k));
    }
  }
}

std::vector<double> binned_wavelengths_nm(const std::vector<double>& wavelengths_nm, int k) {
  const int out_bands = binned_band_count(static_cast<int>(wavelengths_nm.size()), k);
  std::vector<double> out(static_cast<std::size_t>(out_bands));
  for (int b = 0; b < out_bands; ++b) {
    double sum = 0;
    for (int i = 0; i < k; ++i) sum += wavelengths_nm[static_cast<std::size_t>(b * k + i)];
    out[static_cast<std::size_t>(b)] = sum / k;
  }
  return out;
}

}  // namespace lf::sim
