# The laser-to-FOV calibration's set-up (thesis 5.4.3, fig. 24; docs/thesis-method.md
# "Calibrations"): a flat block 12 mm tall whose end facing the camera lies on the camera line, the
# block ahead of it under the laser spot, the camera focused on its top. The calibration moves the
# spot back until it leaves the block. The block's top is the table's laminate: a top that reflects
# more or less than the table shifts the half-step point of the edge by up to a tenth of a mm (see
# lf/core/block_edges.h).
description: "docs/thesis-method.md calibrations: laminate block 12 mm tall, x 0 (the camera line) to 50, 30 mm wide; laser-to-FOV set-up"
scan: {start_x_mm: 0, length_mm: 40, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-80, 70], y_range_mm: [-45, 45]}
height:
  generator: block
  start_x_mm: 0
  length_mm: 50
  width_mm: 30
  height_mm: 12
materials: [table]
surface:
  base: table
  texture: {amplitude: 0.05, correlation_mm: 1.0, seed: 7}
