#pragma once
// The rig's drivers, opened from a rig file: serial ports (real ttys, or the emulated rig's
// pseudo-terminals), the stage axes with their limits (Z: the safe range) and the laser.
#include <memory>
#include <optional>
#include <string>

#include "lf/hw/ild1302_sensor.h"
#include "lf/hw/posix_serial_port.h"
#include "lf/hw/realtime_clock.h"
#include "lf/hw/realtime_harness.h"
#include "lf/hw/stage_link.h"
#include "rig_file.h"

namespace lf::app {

/// Port paths to use instead of the file's (the emulated rig's pseudo-terminals).
struct RigPorts {
  std::string laser, x, z;
};

class RigDevices {
 public:
  /// Opens every port; throws std::system_error naming the port when one cannot be opened.
  /// with_laser false: stages only (jog).
  RigDevices(const RigFile& rig, const RigPorts& ports, hw::RealtimeClock clock,
             bool with_laser = true);
  ~RigDevices();

  hw::StageLink& stage(AxisId axis) { return axis == AxisId::kX ? x_link_ : z_link_; }
  hw::RealtimeDevices realtime(LineCamera* camera);
  hw::RealtimeParams params() const;

 private:
  struct Stage {
    std::unique_ptr<hw::PosixSerialPort> port;
    std::optional<hw::XimcAxis> ximc;
    std::optional<hw::ZaberAxis> zaber;
  };
  void open_stage(AxisId axis, const RigStage& cfg, const std::string& path, std::int64_t min,
                  std::int64_t max, Stage& out, hw::StageLink& link);

  RigFile rig_;
  hw::RealtimeClock clock_;
  Stage x_, z_;
  hw::StageLink x_link_, z_link_;
  std::unique_ptr<hw::PosixSerialPort> laser_port_;
  std::optional<hw::Ild1302Sensor> laser_;
  std::string laser_name_;
};

}  // namespace lf::app
