# Laser failure cases on a flat table (thesis 5.5, docs/fidelity.md F7): a shiny ketchup patch and a
# lamp hot spot on the track, each of which should make the sensor report "no measurement".
description: "docs/fidelity.md F7: flat table with a specular ketchup patch at x 24-32 and a lamp hot spot (1/e^2 radius 4 mm) at x = 44; both lie beyond where the pre-run calibrates (laser at x 13.65-15), as in the thesis, where the failures happened during scans"
scan: {start_x_mm: 0, length_mm: 50, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 85], y_range_mm: [-45, 45]}
height:
  generator: flat
  height_mm: 0
materials: [table, ketchup]
surface:
  base: table
  texture: {amplitude: 0.05, correlation_mm: 1.0, seed: 4}
  regions:
    - {shape: rectangle, material: ketchup, specular: true, x_range_mm: [24, 32], y_range_mm: [-10, 10]}
lamps:
  - {x_mm: 44, y_mm: 0, radius_mm: 4, intensity: 5}
