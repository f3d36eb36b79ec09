# The thesis rig (docs/rig.md, docs/protocols.md) for `linefocus rig --config`.
# Every key is optional: a missing one keeps the value shown here (the built-in thesis rig).
# Positions are the stage controllers' native counts. The thesis sets every position to 1000000
# at start-up (thesis 7.8.4): set the controllers' counters the same way (XIMC `zero` then a
# move, or the vendor tool) before a scan, so the limits below mean what they say.

laser:
  type: ild1302            # optoNCDT ILD1302-200 (60 mm start of range, 200 mm range, 750 Hz)
  port: /dev/ttyUSB0       # its RS422-USB converter
  baud: 115200             # 8N1; ILD1402 protocol default (the 1302's own default is unverified)
  resolution_bits: 12      # 12: ILD1401-compatible output as the thesis read it (raw 40..4055)

x:                         # Isel LF4 mechanics, 490 mm travel, on a Standa 8SMC controller
  type: ximc               # Standa 8SMC4/5 XIMC binary protocol (115200 baud, 8N2)
  port: /dev/ttyACM0
  baud: 115200
  limit_min_counts: 848560   # 1000000 -/+ 240 mm x 631 counts/mm: 5 mm short of each end
  limit_max_counts: 1151440
  counts_per_mm: 631       # the thesis's automatic calibration
  jog_speed: 450           # speed value `rig jog x` uses (XIMC: steps/s)
  reply_timeout_s: 0.5     # no reply within this: the stage has stopped answering

z:                         # Standa 8MT175-100 (100 mm travel, 10 mm/s), 25 kg camera on it
  type: ximc
  port: /dev/ttyACM1
  baud: 115200
  limit_min_counts: 925072   # 1000000 -/+ 48 mm x 1561 counts/mm
  limit_max_counts: 1074928
  counts_per_mm: 1561
  jog_speed: 400
  reply_timeout_s: 0.5

camera:                    # the hyperspectral camera; focus control works without one
  type: none               # none | aravis: a GenICam camera (GigE/USB3 Vision) through Aravis
  # device: "Fake_1"       # Aravis device id (arv-tool-0.8 lists them); Fake_1: Aravis's simulator
  # pixels: 1600           # frame width = spatial pixels (0 or absent: the camera's)
  # bands: 160             # frame height = spectral bands: one frame is one scan line
  # pixel_format: mono16   # mono16 | mono8 (widened to 16 bit, not scaled)
  # line_rate_hz: 100      # AcquisitionFrameRate = lines per second
  # exposure_us: 5000
  # wavelength_first_nm: 400   # the cube header's wavelengths, evenly spread over the bands
  # wavelength_last_nm: 1000

# Every Z target is clamped into this range before a byte is sent (higher counts move the camera
# down towards the object). Must lie inside z's limits.
z_safe_range:
  min_counts: 929755       # 1000000 -/+ 45 mm x 1561 counts/mm
  max_counts: 1070245

watchdog:
  stage_poll_s: 0.02       # each stage's status is read this often
  laser_publish_s: 0.02    # the newest laser reading goes to the controller this often
  laser_silence_s: 0.5     # no laser byte for this long: stop (stream stopped, cable out)
  laser_invalid_s: 5       # no valid distance for this long: stop (cannot see the object)
