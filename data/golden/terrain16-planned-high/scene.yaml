# The template of the terrain evaluation sets (scenes/README.md, "Terrain sets"):
# scripts/terrain_set.sh copies it once per seed, setting the description, kind and seed lines.
# The object (35-45 mm long, 0-25 mm tall, drawn from the seed) starts 20 mm after the scan start,
# so that the pre-run sees only the table, and ends by x = 75 at the latest (a turned tile), so
# that the camera ends on the table.
description: "terrain tuning set: seed 16, kind fractal (scenes/README.md, terrain sets)"
scan: {start_x_mm: 0, length_mm: 85, track_y_mm: 0}
grid: {mm_per_px: 0.1}
height:
  generator: terrain
  kind: fractal
  seed: 16
materials: [table, stone]
surface:
  base: table
  texture: {amplitude: 0.05, correlation_mm: 1.0, seed: 1}
  regions:
    - {shape: rectangle, material: stone, where_height_above_mm: 0.2}
