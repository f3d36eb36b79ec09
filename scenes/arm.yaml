# A forearm with a fake wound of ketchup and mayonnaise (thesis 5.6.5; docs/fidelity.md F1, F9). The
# thesis measures a 17 deg slope along the scan (the elbow lifted ~2 cm on top of the forearm's own
# taper) and the normal-speed log (7.5.1) shows steady -1.0..-1.7 mm adjustments per ~4.15 mm
# refocus (= tan 17 deg), a local rise near x = 79 and large drops at 87-91 mm: modelled as a bump
# at x = 88 followed by the wound's deepest crater. The scan runs from the elbow towards the wrist.
description: "Thesis 5.6.5, docs/rig.md: forearm sloping 17 deg along the scan (88 mm at x = 0 down to 45 mm at x = 140), radius 35 mm across, wound x 65-110 with 1-2 mm craters 3-8 mm wide and a 2.5 mm bump at x = 88"
scan: {start_x_mm: 0, length_mm: 140, track_y_mm: 0}
grid: {mm_per_px: 0.1, x_range_mm: [-20, 160], y_range_mm: [-45, 45]}
height:
  generator: arm
  start_x_mm: 0
  height_at_start_mm: 88
  slope_deg: 17
  radius_mm: 35
  craters:
    - {x_mm: 70, y_mm: 2, depth_mm: 1.2, width_mm: 4}
    - {x_mm: 78, y_mm: -4, depth_mm: 1.0, width_mm: 3}
    - {x_mm: 95, y_mm: 0, depth_mm: 2.0, width_mm: 7}
    - {x_mm: 104, y_mm: -3, depth_mm: 1.5, width_mm: 5}
  bumps:
    - {x_mm: 88, y_mm: 0, height_mm: 2.5, width_mm: 6}
materials: [skin, wound, ketchup, mayonnaise]
surface:
  base: skin
  texture: {amplitude: 0.08, correlation_mm: 0.4, seed: 7}
  regions:
    - {shape: ellipse, material: wound, center_mm: [88, 0], radii_mm: [23, 12]}
    - {shape: ellipse, material: ketchup, center_mm: [93, -1], radii_mm: [13, 8]}
    - {shape: ellipse, material: mayonnaise, center_mm: [76, 3], radii_mm: [6, 4]}
    - {shape: ellipse, material: ketchup, center_mm: [104, -3], radii_mm: [4, 3]}
