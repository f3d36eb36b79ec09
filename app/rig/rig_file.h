#pragma once
// rig.yaml: which serial ports the rig's devices are on and how far each stage may go. The
// defaults are the thesis rig (rig/thesis_rig.yaml documents every key). Positions are the
// stage controllers' native counts; the Z safe range is what every Z target is clamped to.
#include <cstdint>
#include <string>

namespace lf::app {

/// One stage and its controller.
struct RigStage {
  std::string type = "ximc";  ///< ximc (Standa 8SMC4/5) | zaber (Zaber ASCII)
  std::string port;           ///< e.g. /dev/ttyACM0; ignored with --emulate
  int baud = 115200;
  int device = 1;       ///< zaber: device number on the daisy chain
  int device_axis = 1;  ///< zaber: axis of that device
  std::int64_t limit_min_counts = 0;  ///< never commanded outside these
  std::int64_t limit_max_counts = 0;
  double counts_per_mm = 0.0;  ///< for jog --mm and messages
  std::int64_t jog_speed = 400;  ///< speed value jog uses (XIMC: steps/s)
  double reply_timeout_s = 0.5;
};

/// The hyperspectral camera. Focus control needs none (the thesis rig recorded with its own
/// software); with one, `rig scan` writes the lines it delivers to the run's ENVI cube.
struct RigCamera {
  std::string type = "none";  ///< none | aravis (GenICam through Aravis, needs LF_WITH_ARAVIS)
  std::string device;         ///< Aravis device id, e.g. "Fake_1"; empty: the first camera found
  int pixels = 0;             ///< frame width = spatial pixels; 0 keeps the camera's
  int bands = 0;              ///< frame height = spectral bands; 0 keeps the camera's
  std::string pixel_format = "mono16";  ///< mono16 | mono8
  double line_rate_hz = 0.0;  ///< AcquisitionFrameRate; 0 keeps the camera's
  double exposure_us = 0.0;   ///< 0 keeps the camera's
  /// The header's wavelengths, spread evenly over the bands (no per-camera calibration yet).
  double wavelength_first_nm = 400.0;
  double wavelength_last_nm = 1000.0;
};

struct RigFile {
  std::string path = "(built-in thesis rig)";
  std::string laser_type = "ild1302";
  std::string laser_port;
  int laser_baud = 115200;
  int laser_resolution_bits = 12;  ///< 12 (ILD1401 mode, as the thesis) or 14
  RigStage x, z;
  RigCamera camera;
  std::int64_t z_safe_min_counts = 0;  ///< inside z's limits
  std::int64_t z_safe_max_counts = 0;
  double stage_poll_s = 0.02;
  double laser_publish_s = 0.02;
  double laser_silence_s = 0.5;
  double laser_invalid_s = 5.0;

  /// The thesis rig: positions start at 1000000 (thesis 7.8.4), X 490 mm at 631 counts/mm, Z
  /// 100 mm at 1561 counts/mm, a few mm short of the travel ends.
  static RigFile thesis_defaults();
};

/// Reads and checks a rig file on top of the thesis defaults. Throws lf::InputError
/// "<file>:<line>: <key>: <problem>" for unknown keys, wrong types, bad values.
RigFile load_rig_file(const std::string& path);

/// The file's values as YAML (recorded in a run's config.yaml).
std::string rig_file_yaml(const RigFile& rig);

}  // namespace lf::app
