scene: scenes/lego.yaml
speed: high
controller_policy: oracle-driven
calibration_file: /root/.config/linefocus/calibration.yaml
calibration_status: "missing: the thesis's values"
camera:
  pixels: 1600
  bands: 40
  band_binning: 1
  wavelength_min_nm: 400
  wavelength_max_nm: 1000
  gsd_mm: 0.055
  frame_period_s: 0.01
  dof_mm: 2.5
  sigma0_px: 0.47
  read_noise_dn: 20
  dark_offset_dn: 0
  signal_dn_at_white: 40000
  focus_distance_mm: 300
rig:
  laser:
    tilt_deg: 15
    offset_mm: 13.65
    standoff_mm: 170
    noise_mm: 0.09
    average_count: 75
    raw_rate_hz: 750
    latency_s: 0.002
    correlated_noise_mm: 0.025
    correlated_noise_time_s: 0.03
    linearity_mm: 0.1
    triangulation_deg: 14
    spot_diameter_start_mm: 2.1
    spot_diameter_end_mm: 2.3
    min_return: 0.05
    saturation: 1
    specular_gain: 3
    footprint_rate_hz: 75
  x:
    counts_per_mm: 631
    speed_gain_counts_per_s: 8.87
    speed_offset_counts_per_s: 0
    max_speed_mm_s: 20
    accel_mm_s2: 50
    decel_mm_s2: 50
    pause_s: 0.08
    slip_above_setting: 1000
    slip_fraction: 0.03
    microstep_max_setting: 600
  z:
    counts_per_mm: 1561
    speed_gain_counts_per_s: 8.911226362972073
    speed_offset_counts_per_s: 197.37564383610473
    max_speed_mm_s: 10
    accel_mm_s2: 10
    decel_mm_s2: 20
    pause_s: 0.08
    slip_above_setting: 1000
    slip_fraction: 0.03
    microstep_max_setting: 600
  vibration:
    frequency_hz: 10
    damping: 0.003
    accel_gain: 0.3
    ripple_gain: 1.4
    ripple_speed_mm_s: 3
    ripple_phase_deg: 0
  timing:
    command_latency_s: 0.005
    tick_jitter_s: 0
  focus_offset_mm: 0
controller:
  refocus_period_mm: 3
  deadband_mm: 0.5
  recommand_threshold_mm: 0.5
  tick_period_s: 0.1
  scan_speed_setting: 450
  scan_length_mm: 50
  prerun_z_travel_counts: 8000
  prerun_z_speed_setting: 400
  speed_setting_min: 50
  speed_setting_max: 1000
  z_low_counts: 921950
  z_high_counts: 1078050
  dof_mm: 2.5
  max_vibration_px: 0.5
  vibration:
    frequency_hz: 10
    damping: 0.003
    accel_gain: 0.3
    ripple_gain: 1.4
    ripple_speed_mm_s: 3
  camera_gsd_mm: 0.055
calibration:
  x_counts_per_mm: 631
  laser_offset_mm: 13.65
  z_velocity_a: -22.1491
  z_velocity_b: 0.112218
  laser_tilt_deg: 0
  z_counts_per_mm: 0
  laser_delay_s: 0
  z_speed:
    setting_100_counts_per_s: 0
    setting_200_counts_per_s: 0
    setting_300_counts_per_s: 0
    setting_400_counts_per_s: 0
    setting_500_counts_per_s: 0
    setting_600_counts_per_s: 0
    setting_700_counts_per_s: 0
    setting_800_counts_per_s: 0
    setting_900_counts_per_s: 0
    setting_1000_counts_per_s: 0
  z_microstep_max_setting: 600
  z_accel_counts_per_s2: 0
  z_decel_counts_per_s2: 0
  z_latency_s: 0
  z_pause_s: 0
  x_decel_mm_s2: 50
sim:
  dt_s: 5e-04
  seed: 1
  max_time_s: 1800
oracle:
  driver: oracle-lookahead
  no_vibration_artifacts: false
  knot_period_s: 0.2
  z_step_mm: 0.1
  lookahead_mm: 13.65
  lookahead_tilt_deg: 15
