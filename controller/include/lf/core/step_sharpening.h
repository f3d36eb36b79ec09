#pragma once
// A step seen through the 2.1-2.3 mm spot is a ramp about as wide as the spot (every reading
// whose footprint straddles the edge is a centroid between the two sides), and a staircase where
// readings are sparse. The camera sees the step itself, so a monotonic stretch no wider than
// kFootprintMm that rises or falls by more than kMinStepMm at more than kSteepSlope on average is
// put back as a step. Where: the beam leans back towards the camera, so it sees the upper side
// right up to its edge and the lower side only up to (step height) * tan(tilt) before it; the
// readings in between mix the two. The step is where the upper side ends, and the stretch takes
// the lower side's height.
#include <vector>

namespace lf {

/// f: heights (mm, up positive) every ds_mm along the scan; sharpened in place.
void sharpen_steps(std::vector<double>& f, double ds_mm);

}  // namespace lf
