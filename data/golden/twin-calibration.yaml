# linefocus calibration: written by 'linefocus calibrate', read by 'linefocus scan'
x_counts_per_mm:
  value: 630.9097756893863
  uncertainty: 0.3782976479388748
  method: "block of 50 mm swept both ways at setting 300, ends located to sub-sample, the shadowed one with a top/table reflectance ratio of 1.60 fitted"
  date: "2026-12-25T10:43:01Z"
  rig: "sim twin e52214130d9e97f3"
laser_offset_mm:
  value: 13.653254412762292
  uncertainty: 0.009338971705685189
  method: "block edge on the camera line crossed both ways at setting 200"
  date: "2026-12-25T10:43:01Z"
  rig: "sim twin e52214130d9e97f3"
laser_delay_s:
  value: 0.0553830274053027
  uncertainty: 0.0015981063964767785
  method: "from the laser-to-FOV edge crossed both ways"
  date: "2026-12-25T10:43:01Z"
  rig: "sim twin e52214130d9e97f3"
laser_tilt_deg:
  value: 14.956767035613712
  uncertainty: 0.04050202289108861
  method: "block edge swept at two camera heights 20000 counts apart"
  date: "2026-12-25T10:43:01Z"
  rig: "sim twin e52214130d9e97f3"
z_counts_per_mm:
  value: 1566.8369859320326
  uncertainty: 2.4291184840764433
  method: "camera raised 20000 counts over a block, the reading's change through the tilted beam"
  date: "2026-12-25T10:43:01Z"
  rig: "sim twin e52214130d9e97f3"
z_velocity:
  method: "cruise fits at settings 100-1000 excluding the ramps; ramps from start delays and run-on; pause from a re-commanded move"
  date: "2026-12-25T10:43:01Z"
  rig: "sim twin e52214130d9e97f3"
  microstep_max_setting: 600
  speed_counts_per_s:
    100: {value: 1088.5080472867112, uncertainty: 0.03908656216368386}
    200: {value: 1979.640179910045, uncertainty: 0.04055316859186454}
    300: {value: 2870.738655266485, uncertainty: 0.04187641443222243}
    400: {value: 3761.875662150893, uncertainty: 0.04357843504486534}
    500: {value: 4652.987843798525, uncertainty: 0.09802937588277044}
    600: {value: 5544.1131038772555, uncertainty: 0.0685420928763023}
    700: {value: 6435.212693171089, uncertainty: 0.048939363915273815}
    800: {value: 7326.329004329003, uncertainty: 0.051402199048051}
    900: {value: 8217.454557786215, uncertainty: 0.053630156572298235}
    1000: {value: 9108.590462833097, uncertainty: 0.06516001702668864}
  accel_counts_per_s2: {value: 15609.245577674847, uncertainty: 3.387700869822318}
  decel_counts_per_s2: {value: 31229.772012898004, uncertainty: 16.463428456121036}
  latency_s: {value: 0.004384544758103834, uncertainty: 3.119093092561219e-05}
  pause_s: {value: 0.07998074328941587, uncertainty: 4.4935790300498474e-05}
