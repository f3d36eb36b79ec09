# Two-step LEGO structure on the table (thesis 5.6.6, fig. 35; RIG.md F8). Steps 9 and 18 mm,
# studs 1.8 mm, 48 mm long. The split 16 + 32 mm (2 + 4 stud pitches) follows the normal-speed log
# (thesis 7.5.2): the step-ups are first seen at x = 16.8 and 33.4 mm and the drop at 66.7 mm, with
# the previous refocus checks at 12.7, 29.3 and 62.6 mm seeing nothing, so the edges lie near
# 15, 31 and 63 mm. The camera starts focused on the table 15 mm before the structure.
description: "RIG.md/thesis 5.6.6: two steps 9 and 18 mm, studs 1.8 mm (4.8 mm dia, 8 mm pitch), 48 mm long (16 + 32 mm from the 7.5.2 log), 32 mm wide, x 15-63"
scan: {start_x_mm: 0, length_mm: 80, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 100], y_range_mm: [-45, 45]}
height:
  generator: lego
  start_x_mm: 15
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
    - {shape: rectangle, material: lego_red, where_height_above_mm: 0.5, x_range_mm: [15, 31], y_range_mm: [-16, 16]}
    - {shape: rectangle, material: lego_yellow, where_height_above_mm: 0.5, x_range_mm: [31, 47], y_range_mm: [-16, 16]}
    - {shape: rectangle, material: lego_blue, where_height_above_mm: 0.5, x_range_mm: [47, 63], y_range_mm: [-16, 0]}
    - {shape: rectangle, material: lego_white, where_height_above_mm: 0.5, x_range_mm: [47, 63], y_range_mm: [0, 16]}
