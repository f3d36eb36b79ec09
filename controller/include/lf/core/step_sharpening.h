#pragma once
// A step seen through the 2.1-2.3 mm spot is a ramp (every reading whose footprint straddles the
// edge is a centroid between the two sides), and a staircase where readings are sparse. The
// camera sees the step itself, so a monotonic stretch no wider than kFootprintMm (6 mm: the spot
// plus the shadow of a 9 mm step) that rises or falls by more than kMinStepMm at more than
// kSteepSlope on average is put back as a step; a rise between gentle slopes or flats (one
// monotonic run with them, since changes at the noise level do not end a run) by each of the
// run's steep parts, and so is a staircase whose ramps meet: two rises with a ledge between that
// the map holds level and readings lie on. Where, on the scan's way (increasing s):
// - a rise: the beam, leaning back towards the camera, is shadowed by the step, so the lower side
//   near the edge is never seen and the readings reach the upper side only at the edge: the step
//   is where they come within a tenth of the rise of it;
// - a fall: the beam sees the face itself, whose readings the tilt correction places at the
//   face's x, from the top to the bottom: the step is at half the height.
#include <cstddef>
#include <vector>

namespace lf {

/// The laser spot's 1/e^2 diameter at the start of the range (ILD1302-200: 2.1 mm, growing to
/// 2.3): changes in the map closer than this are parts of one step.
inline constexpr double kSpotDiameterMm = 2.1;

/// Which ramps to put back as steps. A rise's ramp is always an artefact of the spot and the
/// shadow; a fall's is the face itself, which may be a real steep flank (a stone's) as well as a
/// vertical drop: only where a step is already assumed (to place a stop before it) are falls
/// sharpened too.
enum class SharpenRamps { kRises, kRisesAndFalls };

/// A laser reading as the map keeps it: where the tilt places the spot, and the height it read.
struct HeightReading {
  double s_mm = 0.0;
  double height_mm = 0.0;
};

/// A stretch of the map on a fine grid, and the readings it was made from.
struct MapCells {
  std::vector<double> height_mm;  ///< mm, up positive, every ds_mm from from_mm
  double from_mm = 0.0;
  double ds_mm = 0.0;
  std::vector<HeightReading> readings;  ///< sorted by s_mm
  double s_mm(std::size_t cell) const { return from_mm + static_cast<double>(cell) * ds_mm; }
};

/// Sharpens map.height_mm in place. Two rises closer than a step's ramp are one step, unless the
/// map holds a ledge between them that readings lie on.
void sharpen_steps(MapCells& map, SharpenRamps which);

/// Moves every rise that sharpen_steps left in the map to where the readings say its edge is,
/// within the flat sides sharpen_steps gave it. A rise's wall faces the camera and is in the
/// beam's shadow: while the spot straddles the edge, part of it lights the top and the rest the
/// floor height * tan(tilt) nearer the camera, and the reading is a mix of the two, half-way when
/// the beam, at the top's height, is on the edge (block_edges.h places a block's shadowed end in
/// calibration the same way). The tilt tags each mixed reading at a height between the two; moved
/// back to where the beam crossed the top's height, the readings rise through half the step at the
/// edge. sharpen_steps' fixed fraction of the ramp in tagged positions depends on the step's height
/// instead (half a millimetre late for a 5 mm step). Half the step is the edge only where top and
/// floor reflect alike: where the readings are dense enough, with both flats in them, the edge is
/// where fit_mixed_rise puts it (mixed_rise_fit.h; red ABS on a grey table: 0.25 mm after
/// half-way).
void place_rises(MapCells& map, double tan_tilt);

/// Puts back as a step every fall in the map that the readings show to be a vertical face: the beam
/// runs down such a face and the tilt tags every reading on it at the face's x, so readings
/// part-way down all lie within kFaceSpanMm of each other. The step goes at their median; the
/// cells within blur_mm of it (the map's median window) take the heights just outside. A steep
/// flank (a stone's) spreads its readings along the scan and stays a ramp.
void sharpen_vertical_falls(MapCells& map, double blur_mm);

}  // namespace lf
