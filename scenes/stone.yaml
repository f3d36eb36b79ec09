# An irregular stone, scanned from one end down to the table (thesis 5.6.7, fig. 36;
# docs/fidelity.md F1, F10). The track profile is built from the no-focus run of F10, relative to
# the start height h0 = 21.5 mm: +3.5 mm near x = 12 (3.54 mm at 12.26), back to h0 at x = 30,
# 11.55 mm below h0 at x = 47, then the drop to the table by x ~ 50. The crest is just before
# 12.3 mm so the flank where the pre-run calibrates (the laser 13.65 mm ahead of the start) falls
# at ~0.2, the slope that with the 15 deg tilt gives F1's +5..7 % steps/mm. Peak ~25 mm. Yellow
# veins on grey stone.
description: "Thesis 5.6.7, docs/fidelity.md F10: stone 25 mm at its crest; track height rel. to the start +3.5 mm at x 10-12.3, 0 at 30, -11.5 at 47, table from ~51; ~50 mm wide"
scan: {start_x_mm: 0, length_mm: 60, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 80], y_range_mm: [-45, 45]}
height:
  generator: stone
  profile_mm:
    - [-9, 0]
    - [-6, 12]
    - [-3, 18.5]
    - [0, 21.5]
    - [5, 24.0]
    - [11, 25.1]
    - [13.5, 24.6]
    - [20, 23.0]
    - [30, 21.3]
    - [38, 18.4]
    - [44, 14.6]
    - [47, 9.9]
    - [48.5, 6.0]
    - [49.5, 2.0]
    - [50.5, 0.3]
    - [51.5, 0]
  half_width_mm: 25
  width_variation: 0.15
  roughness_mm: 0.2
  roughness_correlation_mm: 5
  seed: 42
materials: [table, stone, stone_yellow]
surface:
  base: table
  texture: {amplitude: 0.12, correlation_mm: 0.6, seed: 8}
  regions:
    - {shape: rectangle, material: stone, where_height_above_mm: 0.2}
    - {shape: veins, material: stone_yellow, where_height_above_mm: 0.2, correlation_mm: 6, threshold: 0.12, seed: 9}
