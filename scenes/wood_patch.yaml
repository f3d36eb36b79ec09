# The wooden box with a piece of coloured paper fastened to it (thesis fig. 16): a contrast change
# that fools passive focus measures while the height stays the same (paper thickness ignored).
description: "Thesis fig. 16 / docs/rig.md: flat wood box (top 20 mm) with a red paper patch 10 x 24 mm at x 15-25"
scan: {start_x_mm: 0, length_mm: 40, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 60], y_range_mm: [-45, 45]}
height:
  generator: flat
  height_mm: 20
materials: [wood, paper_red, table]
surface:
  base: wood
  texture: {amplitude: 0.15, correlation_mm: 0.4, seed: 2}
  regions:
    # The grain of wood_flat.yaml (the same box), under the paper.
    - {shape: veins, material: table, correlation_mm: 4, threshold: 0.06, seed: 5}
    - {shape: rectangle, material: paper_red, x_range_mm: [15, 25], y_range_mm: [-12, 12]}
