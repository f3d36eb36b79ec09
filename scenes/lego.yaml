# Two-step LEGO structure on the table (thesis 5.6.6, fig. 35; docs/fidelity.md F8). Steps 9 and
# 18 mm, studs 1.8 mm, 48 mm long, split 16 + 32 mm (2 + 4 stud pitches). Placement from the
# normal-speed log (thesis 7.5.2): the thesis code aims each refocus at samples tagged up to
# int(x + 3) mm, tags them 13 mm (not 13.65) ahead, and its 15 deg beam meets a step top 2.4 mm
# before the edge. The checks at x = 12.7 and 29.3 mm saw nothing and those at 16.8 and 33.4 mm saw
# the steps, which puts the step-ups near 19 and 35 mm; the drop follows 48 mm after the start, at
# 67 mm (the log's -20.7 mm at 66.7 mm). The camera starts focused on the table 19 mm before the
# structure.
description: "docs/rig.md, thesis 5.6.6: two steps 9 and 18 mm, studs 1.8 mm (4.8 mm dia, 8 mm pitch), 48 mm long (16 + 32 mm), 32 mm wide, x 19-67 placed from the 7.5.2 log"
scan: {start_x_mm: 0, length_mm: 80, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 100], y_range_mm: [-45, 45]}
height:
  generator: lego
  start_x_mm: 19
  length_mm: 48
  first_step_length_mm: 16
  first_step_height_mm: 9
  second_step_height_mm: 18
  width_mm: 32
  stud_height_mm: 1.8
  stud_diameter_mm: 4.8
  stud_pitch_mm: 8
materials: [table, lego_red, lego_yellow, lego_blue, lego_white]
surface:
  base: table
  texture: {amplitude: 0.03, correlation_mm: 2.0, seed: 6}
  regions:
    # Brick colours only on the bricks: the height test keeps the table around them grey.
    - {shape: rectangle, material: lego_red, where_height_above_mm: 0.5, x_range_mm: [19, 35], y_range_mm: [-16, 16]}
    - {shape: rectangle, material: lego_yellow, where_height_above_mm: 0.5, x_range_mm: [35, 51], y_range_mm: [-16, 16]}
    - {shape: rectangle, material: lego_blue, where_height_above_mm: 0.5, x_range_mm: [51, 67], y_range_mm: [-16, 0]}
    - {shape: rectangle, material: lego_white, where_height_above_mm: 0.5, x_range_mm: [51, 67], y_range_mm: [0, 16]}
