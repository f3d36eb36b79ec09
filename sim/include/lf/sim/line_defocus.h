#pragma once
// Ground truth of one camera line, pixel by pixel: how far each pixel's surface is from the focal
// plane, and how far its image lands from where an in-focus, vibration-free camera would put it.
#include <span>

#include "lf/sim/camera_params.h"

namespace lf::sim {

/// A line of sight displaced by more than this many pixels shows as line jitter in the image
/// (docs/physics.md 3.4: 0.1 mrad of rocking at 300 mm moves the line ~0.5 px; docs/fidelity.md
/// F8).
inline constexpr double kVisibleJitterPx = 0.5;

struct LineDefocus {
  double in_dof_fraction = 0.0;  ///< pixels with |surface - focal plane| <= dof_mm
  double rms_defocus_mm = 0.0;   ///< RMS over the line's pixels
  double max_defocus_mm = 0.0;
  double rms_distortion_px = 0.0;  ///< RMS image displacement over the line's pixels
  double max_distortion_px = 0.0;
};

/// surface_mm[p] is the height under pixel p; the optical axis is on pixel size / 2 (the track
/// pixel, LineRenderer::track_pixel). A pixel's image displacement has two parts:
/// - along track, line_of_sight_offset_px: the whole line looks off its nominal position
///   (rocking excited by Z moves);
/// - across track, the magnification change of the non-telecentric lens: an object at distance
///   d = s + (z_focal - surface) instead of the focus distance s images at s / d of its nominal
///   offset from the axis, so pixel p moves by (p - axis) * (s / d - 1) pixels.
/// The distortion is the length of that displacement vector. Throws std::invalid_argument when
/// surface_mm is empty or a pixel's object distance is not positive.
LineDefocus measure_line_defocus(std::span<const float> surface_mm, double z_focal_mm,
                                 const CameraParams& camera, double line_of_sight_offset_px);

}  // namespace lf::sim
