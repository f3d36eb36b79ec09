# The flat homogeneous wooden box of the passive-focus tests (thesis 4.2, docs/fidelity.md F11): its
# grain is the only image content, so focus measures vary with texture alone.
description: "docs/fidelity.md F11: flat homogeneous wood box (texture like skin); top 20 mm above the table"
scan: {start_x_mm: 0, length_mm: 40, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 60], y_range_mm: [-45, 45]}
height:
  generator: flat
  height_mm: 20
materials: [wood, table]
surface:
  base: wood
  texture: {amplitude: 0.15, correlation_mm: 0.4, seed: 2}
  # Grain: soft lighter streaks a few mm apart. The fine texture alone is statistically uniform,
  # so every measure would vary only by sampling noise; real grain changes the contrast along
  # the scan, which is what made the thesis's measures spread (docs/fidelity.md F11).
  regions:
    - {shape: veins, material: table, correlation_mm: 4, threshold: 0.06, seed: 5}
