# The flat homogeneous wooden box of the passive-focus tests (thesis 4.2, RIG.md F11): its grain
# is the only image content, so focus measures vary with texture alone.
description: "RIG.md F11: flat homogeneous wood box (texture like skin); top 20 mm above the table"
scan: {start_x_mm: 0, length_mm: 40, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 60], y_range_mm: [-45, 45]}
height:
  generator: flat
  height_mm: 20
materials: [wood]
surface:
  base: wood
  texture: {amplitude: 0.15, correlation_mm: 0.4, seed: 2}
