#pragma once
// Parameters of the simulated push-broom camera (HySpex VNIR-1600 on the thesis rig). Numbers and
// their basis: docs/physics.md sections 1 and 5; docs/rig.md "Hardware".
#include <cmath>
#include <string>
#include <vector>

#include "lf/core/input_error.h"

namespace lf::sim {

/// Plain config of the camera model. Defaults are the reference rig.
struct CameraParams {
  int pixels = 1600;  ///< spatial pixels across the line
  int bands = 160;
  /// Centres of the first and last band; the bands in between are evenly spaced.
  double wavelength_min_nm = 400.0;
  double wavelength_max_nm = 1000.0;

  /// Across-track pixel footprint on an object at the focus distance.
  double gsd_mm = 0.055;
  double focus_distance_mm = 300.0;
  /// Half-width of the depth of field: |dz| up to this counts as sharp (thesis: ~2.5 mm).
  double dof_mm = 2.5;
  /// In-focus Gaussian PSF across-track; HySpex quotes a spatial FWHM of ~1.1 px -> 1.1/2.355.
  double sigma0_px = 0.47;
  /// Along-track sigma in lines = this * across-track sigma in px: the along-track IFOV is about
  /// twice the across-track one, so the same object-space blur spans half as many samples (§1.4).
  double along_track_factor = 0.5;
  /// Scan distance between consecutive lines: 2.1 mm/s (normal speed) * 30 ms.
  double line_pitch_mm = 0.063;
  /// Scene samples per pixel for the along-track PSF: 5, 3 (Gauss-Hermite rules, both exact for
  /// the PSF's variance) or 1 (no along-track blur). Each sample is a Scene::surface_at call, the
  /// main cost of a line on a textured scene, so 3 or 1 trade fidelity for speed.
  int along_track_samples = 5;
  double frame_period_s = 0.030;
  /// Spectral binning of the written cube: this many adjacent bands averaged into one (1: none).
  int band_binning = 1;

  double full_scale_dn = 65535.0;
  /// Mean DN of a white (reflectance 1) target above the dark offset, set by lamps and exposure.
  double signal_dn_at_white = 40000.0;
  double dark_offset_dn = 0.0;
  double read_noise_dn = 20.0;
  /// Photo-electrons per DN. Shot noise variance in DN^2 is signal_dn / gain. 1 e-/DN gives an SNR
  /// of 200 at white, a modelling choice in the range of scientific line cameras, not a datasheet
  /// value.
  double gain_e_per_dn = 1.0;

  /// Slope of the defocus blur, px of sigma per mm of |dz|, from the "sqrt(2) rule" (§1.3): the
  /// DOF limit is where the defocus term equals the in-focus PSF, sigma_def(dof) = sigma0, so the
  /// total sigma has grown by sqrt(2) there. Derived, so it cannot disagree with sigma0 and dof.
  double beta_px_per_mm() const { return sigma0_px / dof_mm; }
};

/// Band centres in nm, evenly spaced from wavelength_min_nm to wavelength_max_nm inclusive.
inline std::vector<double> band_wavelengths_nm(const CameraParams& params) {
  std::vector<double> out(static_cast<std::size_t>(params.bands > 0 ? params.bands : 0));
  const double step_nm = params.bands > 1 ? (params.wavelength_max_nm - params.wavelength_min_nm) /
                                                static_cast<double>(params.bands - 1)
                                          : 0.0;
  for (std::size_t b = 0; b < out.size(); ++b) {
    out[b] = params.wavelength_min_nm + static_cast<double>(b) * step_nm;
  }
  return out;
}

/// The band whose centre is nearest target_nm (the lower of two as near).
inline int nearest_band(const std::vector<double>& wavelengths_nm, double target_nm) {
  int best = 0;
  for (int b = 1; b < static_cast<int>(wavelengths_nm.size()); ++b) {
    // Strictly closer only, so a tie keeps the lower band.
    if (std::abs(wavelengths_nm[b] - target_nm) < std::abs(wavelengths_nm[best] - target_nm)) {
      best = b;
    }
  }
  return best;
}

/// Throws lf::InputError naming the first camera parameter that cannot work.
inline void validate(const CameraParams& params) {
  auto fail = [](const std::string& what) { throw lf::InputError("camera: " + what); };
  if (params.pixels <= 0) fail("pixels must be > 0");
  if (params.bands <= 0) fail("bands must be > 0");
  if (!(params.wavelength_max_nm >= params.wavelength_min_nm)) {
    fail("wavelength_max_nm must be >= wavelength_min_nm");
  }
  if (!(params.gsd_mm > 0.0)) fail("gsd_mm must be > 0");
  if (!(params.focus_distance_mm > 0.0)) fail("focus_distance_mm must be > 0");
  if (!(params.dof_mm > 0.0)) fail("dof_mm must be > 0");
  if (!(params.sigma0_px >= 0.0)) fail("sigma0_px must be >= 0");
  if (!(params.along_track_factor >= 0.0)) fail("along_track_factor must be >= 0");
  if (!(params.line_pitch_mm > 0.0)) fail("line_pitch_mm must be > 0");
  if (params.along_track_samples != 1 && params.along_track_samples != 3 &&
      params.along_track_samples != 5) {
    fail("along_track_samples must be 1, 3 or 5");
  }
  if (!(params.frame_period_s > 0.0)) fail("frame_period_s must be > 0");
  if (!(params.full_scale_dn > 0.0 && params.full_scale_dn <= 65535.0)) {
    fail("full_scale_dn must be in (0, 65535] (uint16 samples)");
  }
  if (!(params.signal_dn_at_white > 0.0)) fail("signal_dn_at_white must be > 0");
  if (!(params.dark_offset_dn >= 0.0)) fail("dark_offset_dn must be >= 0");
  if (!(params.read_noise_dn >= 0.0)) fail("read_noise_dn must be >= 0");
  if (!(params.gain_e_per_dn > 0.0)) fail("gain_e_per_dn must be > 0");
}

}  // namespace lf::sim
