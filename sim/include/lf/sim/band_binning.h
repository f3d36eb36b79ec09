#pragma once
// Spectral binning of BIL lines: k adjacent bands averaged into one, as a camera's binning mode
// does to trade spectral resolution for signal and file size. A last group of fewer than k bands
// is dropped.
#include <cstdint>
#include <span>
#include <vector>

namespace lf::sim {

/// Bands after binning bands by k.
inline int binned_band_count(int bands, int k) { return k > 0 ? bands / k : bands; }

/// out[b' * pixels + p] = round(mean of in[(b' * k + i) * pixels + p], i < k).
void bin_bands(std::span<const std::uint16_t> in_bil, int pixels, int bands, int k,
               std::span<std::uint16_t> out_bil);

/// Centre wavelength of each binned band: the mean of its k band centres.
std::vector<double> binned_wavelengths_nm(const std::vector<double>& wavelengths_nm, int k);

}  // namespace lf::sim
