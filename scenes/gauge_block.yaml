# A flat block of known length for the X counts/mm and laser-to-FOV calibrations (thesis 5.4,
# docs/thesis-method.md "Calibrations"). The thesis finds the edges by distance jumps of more than
# 10 mm, so the block is 12 mm tall: a 10 mm block would sit exactly on that threshold.
description: "docs/thesis-method.md calibrations: flat block 50 mm long (x 10-60), 30 mm wide, 12 mm tall (edges must jump > 10 mm)"
scan: {start_x_mm: 0, length_mm: 75, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 95], y_range_mm: [-45, 45]}
height:
  generator: block
  start_x_mm: 10
  length_mm: 50
  width_mm: 30
  height_mm: 12
materials: [table, wood]
surface:
  base: table
  texture: {amplitude: 0.05, correlation_mm: 1.0, seed: 5}
  regions:
    - {shape: rectangle, material: wood, where_height_above_mm: 1, x_range_mm: [10, 60], y_range_mm: [-15, 15]}
