# A flat wooden box tilted along the scan (thesis 5.6, docs/rig.md "Scenes": "tilted so the end is
# 6 mm above the start over 550 lines"). 550 lines x 0.063 mm/line = 34.65 mm of run.
description: "docs/rig.md: wood tilted 6 mm over 550 lines; 550 x 0.063 mm = 34.65 mm run; box top 20 mm above the table at the start"
scan: {start_x_mm: 0, length_mm: 45, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 65], y_range_mm: [-45, 45]}
height:
  generator: plane
  start_x_mm: 0
  height_at_start_mm: 20
  rise_mm: 6
  run_mm: 34.65
materials: [wood]
surface:
  base: wood
  texture: {amplitude: 0.15, correlation_mm: 0.4, seed: 2}
