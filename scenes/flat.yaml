# The bare lab table: the reference surface for the pre-run Z steps/mm calibration
# (docs/fidelity.md F1).
description: "Flat table at z = 0 (docs/fidelity.md F1: the table is the steps/mm reference, 1555 counts/mm)"
scan: {start_x_mm: 0, length_mm: 40, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 60], y_range_mm: [-45, 45]}
height:
  generator: flat
  height_mm: 0
materials: [table]
surface:
  base: table
  texture: {amplitude: 0.05, correlation_mm: 1.0, seed: 1}
