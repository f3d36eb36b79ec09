# High-contrast print: black bars on white paper, finer than the 2.1-2.3 mm laser spot
# (thesis fig. 25/26, docs/fidelity.md F6). The height is flat, so every ripple in the laser reading
# is an artefact of reflectance imbalance across the spot.
description: "docs/fidelity.md F6: black/white bars finer than the 2.1-2.3 mm laser spot; 1 mm period, 50 % duty, x 10-30; flat paper on the table"
scan: {start_x_mm: 0, length_mm: 40, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 60], y_range_mm: [-45, 45]}
height:
  generator: flat
  height_mm: 0
materials: [paper_white, black_ink]
surface:
  base: paper_white
  texture: {amplitude: 0.02, correlation_mm: 0.5, seed: 3}
  regions:
    - shape: stripes
      material: black_ink
      x_range_mm: [10, 30]
      y_range_mm: [-40, 40]
      period_mm: 1.0
      duty: 0.5
