#include "rig_devices.h"

#include "lf/core/input_error.h"

namespace lf::app {
namespace {

Duration seconds(double s) { return duration_from_seconds(s); }

}  // namespace

RigDevices::RigDevices(const RigFile& rig, const RigPorts& ports, hw::RealtimeClock clock,
                       bool with_laser)
    : rig_(rig), clock_(clock) {
  // Z is clamped to the safe range (inside its limits), X to its limits.
  open_stage(AxisId::kX, rig.x, ports.x, rig.x.limit_min_counts, rig.x.limit_max_counts, x_,
             x_link_);
  open_stage(AxisId::kZ, rig.z, ports.z, rig.z_safe_min_counts, rig.z_safe_max_counts, z_, z_link_);
  if (!with_laser) return;
  if (ports.laser.empty()) throw InputError(rig.path + ": laser.port is not set");
  // optoNCDT 1302: 8N1 (ILD1402 manual p.34).
  laser_port_ = std::make_unique<hw::PosixSerialPort>(ports.laser,
                                                      hw::SerialConfig{rig.laser_baud, 1});
  hw::Ild1302SensorConfig cfg;
  cfg.resolution =
      rig.laser_resolution_bits == 12 ? hw::Ild1Resolution::k12Bit : hw::Ild1Resolution::k14Bit;
  cfg.baud = rig.laser_baud;
  laser_.emplace(*laser_port_, cfg, [c = clock_] { return c.now(); });
  laser_name_ = "laser (" + rig.laser_type + " on " + ports.laser + ")";
}

RigDevices::~RigDevices() = default;

void RigDevices::open_stage(AxisId axis, const RigStage& cfg, const std::string& path,
                            std::int64_t min, std::int64_t max, Stage& out, hw::StageLink& link) {
  const std::string name = std::string(axis == AxisId::kX ? "X" : "Z") + " stage";
  if (path.empty()) {
    throw InputError(rig_.path + ": " + (axis == AxisId::kX ? "x" : "z") + ".port is not set");
  }
  // XIMC: 8N2 (8SMC5 manual p.209); Zaber ASCII: 8N1.
  out.port = std::make_unique<hw::PosixSerialPort>(
      path, hw::SerialConfig{cfg.baud, cfg.type == "ximc" ? 2 : 1});
  auto now = [c = clock_] { return c.now(); };
  if (cfg.type == "ximc") {
    hw::XimcAxisConfig c;
    c.axis = axis;
    c.min_counts = min;
    c.max_counts = max;
    c.reply_timeout = seconds(cfg.reply_timeout_s);
    out.ximc.emplace(*out.port, c, now);
    link = hw::stage_link(*out.ximc, name + " (ximc on " + path + ")");
  } else {
    hw::ZaberAxisConfig c;
    c.axis = axis;
    c.device = cfg.device;
    c.device_axis = cfg.device_axis;
    c.min_counts = min;
    c.max_counts = max;
    c.reply_timeout = seconds(cfg.reply_timeout_s);
    out.zaber.emplace(*out.port, c, now);
    link = hw::stage_link(*out.zaber, name + " (zaber on " + path + ")");
  }
}

hw::RealtimeDevices RigDevices::realtime(LineCamera* camera) {
  hw::RealtimeDevices d;
  d.stages = {x_link_, z_link_};
  d.laser = laser_ ? &*laser_ : nullptr;
  d.laser_name = laser_name_;
  d.camera = camera;
  return d;
}

hw::RealtimeParams RigDevices::params() const {
  hw::RealtimeParams p;
  p.stage_poll_period = seconds(rig_.stage_poll_s);
  p.laser.publish_period = seconds(rig_.laser_publish_s);
  p.laser.silence_limit = seconds(rig_.laser_silence_s);
  p.laser.invalid_limit = seconds(rig_.laser_invalid_s);
  return p;
}

}  // namespace lf::app
