#include "rig_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>

#include "lf/core/input_error.h"
#include "lf/log/event_format.h"
#include "yaml_file.h"

namespace lf::app {
namespace {

/// Setters by dotted key; each parses the scalar and throws a plain message on a bad value.
/// `text`: the value is a name or a path, which may be quoted; a quoted number is text, refused.
struct Setter {
  std::function<void(const std::string&)> set;
  bool text = false;
  Setter() = default;
  template <typename F,
            typename = std::enable_if_t<std::is_invocable_v<F&, const std::string&>>>
  Setter(F f, bool is_text = false) : set(std::move(f)), text(is_text) {}  // NOLINT: implicit
};

double number(const std::string& v) {
  std::size_t used = 0;
  double d = 0;
  try {
    d = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size()) throw std::invalid_argument("expected a number, got '" + v + "'");
  if (!std::isfinite(d)) throw std::invalid_argument("expected a finite number, got '" + v + "'");
  return d;
}
std::int64_t whole(const std::string& v) {
  std::size_t used = 0;
  long long n = 0;
  try {
    n = std::stoll(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size()) {
    throw std::invalid_argument("expected a whole number, got '" + v + "'");
  }
  return n;
}
Setter positive(double& target) {
  return [&target](const std::string& v) {
    const double d = number(v);
    if (!(d > 0)) throw std::invalid_argument("must be above 0, got " + v);
    target = d;
  };
}
Setter counts(std::int64_t& target) {
  return [&target](const std::string& v) { target = whole(v); };
}
Setter small_int(int& target, int lo, int hi) {
  return [&target, lo, hi](const std::string& v) {
    const std::int64_t n = whole(v);
    if (n < lo || n > hi) {
      throw std::invalid_argument("must be " + std::to_string(lo) + ".." + std::to_string(hi));
    }
    target = static_cast<int>(n);
  };
}
Setter baud(int& target) {
  return [&target](const std::string& v) {
    const std::int64_t n = whole(v);
    static const std::set<std::int64_t> ok = {9600, 19200, 38400, 57600, 115200, 230400, 460800,
                                              921600};
    if (!ok.count(n)) throw std::invalid_argument("not a standard baud rate (9600..921600)");
    target = static_cast<int>(n);
  };
}
Setter one_of(std::string& target, std::set<std::string> allowed) {
  return Setter(
      [&target, allowed](const std::string& v) {
        if (!allowed.count(v)) {
          std::string list;
          for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
          throw std::invalid_argument("'" + v + "' is not one of " + list);
        }
        target = v;
      },
      true);
}
Setter text(std::string& target) {
  return Setter([&target](const std::string& v) { target = v; }, true);
}

void stage_setters(std::map<std::string, Setter>& s, const std::string& name, RigStage& st) {
  s[name + ".type"] = one_of(st.type, {"ximc", "zaber"});
  s[name + ".port"] = text(st.port);
  s[name + ".baud"] = baud(st.baud);
  s[name + ".device"] = small_int(st.device, 1, 99);
  s[name + ".axis"] = small_int(st.device_axis, 1, 9);
  s[name + ".limit_min_counts"] = counts(st.limit_min_counts);
  s[name + ".limit_max_counts"] = counts(st.limit_max_counts);
  s[name + ".counts_per_mm"] = positive(st.counts_per_mm);
  s[name + ".jog_speed"] = [&st](const std::string& v) {
    const std::int64_t n = whole(v);
    if (n < 1 || n > 100000) throw std::invalid_argument("must be 1..100000");
    st.jog_speed = n;
  };
  s[name + ".reply_timeout_s"] = positive(st.reply_timeout_s);
}

std::string n(double v) { return format_number(v); }

}  // namespace

RigFile RigFile::thesis_defaults() {
  RigFile r;
  r.x.limit_min_counts = 1000000 - 240 * 631;
  r.x.limit_max_counts = 1000000 + 240 * 631;
  r.x.counts_per_mm = 631.0;
  r.x.jog_speed = 450;
  r.z.limit_min_counts = 1000000 - 48 * 1561;
  r.z.limit_max_counts = 1000000 + 48 * 1561;
  r.z.counts_per_mm = 1561.0;
  r.z.jog_speed = 400;
  r.z_safe_min_counts = 1000000 - 45 * 1561;
  r.z_safe_max_counts = 1000000 + 45 * 1561;
  return r;
}

RigFile load_rig_file(const std::string& path) {
  const YAML::Node root = load_yaml_file(path, "the rig file");
  if (!root.IsMap()) fail(path, 0, "", "expected a mapping (laser, x, z, z_safe_range, watchdog)");
  RigFile r = RigFile::thesis_defaults();
  r.path = path;
  std::map<std::string, Setter> s;
  s["laser.type"] = one_of(r.laser_type, {"ild1302"});
  s["laser.port"] = text(r.laser_port);
  s["laser.baud"] = baud(r.laser_baud);
  s["laser.resolution_bits"] = [&r](const std::string& v) {
    const std::int64_t b = whole(v);
    if (b != 12 && b != 14) throw std::invalid_argument("must be 12 or 14");
    r.laser_resolution_bits = static_cast<int>(b);
  };
  stage_setters(s, "x", r.x);
  stage_setters(s, "z", r.z);
  s["camera"] = one_of(r.camera.type, {"none"});  // `camera: none`; a camera is a mapping
  s["camera.type"] = one_of(r.camera.type, {"none", "aravis"});
  s["camera.device"] = text(r.camera.device);
  s["camera.pixels"] = small_int(r.camera.pixels, 0, 65535);
  s["camera.bands"] = small_int(r.camera.bands, 0, 65535);
  s["camera.pixel_format"] = one_of(r.camera.pixel_format, {"mono8", "mono16"});
  s["camera.line_rate_hz"] = positive(r.camera.line_rate_hz);
  s["camera.exposure_us"] = positive(r.camera.exposure_us);
  s["camera.wavelength_first_nm"] = positive(r.camera.wavelength_first_nm);
  s["camera.wavelength_last_nm"] = positive(r.camera.wavelength_last_nm);
  s["z_safe_range.min_counts"] = counts(r.z_safe_min_counts);
  s["z_safe_range.max_counts"] = counts(r.z_safe_max_counts);
  s["watchdog.stage_poll_s"] = positive(r.stage_poll_s);
  s["watchdog.laser_publish_s"] = positive(r.laser_publish_s);
  s["watchdog.laser_silence_s"] = positive(r.laser_silence_s);
  s["watchdog.laser_invalid_s"] = positive(r.laser_invalid_s);
  for_each_leaf(path, root, [&](const std::string& key, const YAML::Node& key_node,
                                const YAML::Node& value) {
    const auto it = s.find(key);
    if (it == s.end()) fail(path, line_of(key_node), key, "unknown key");
    if (!value.IsScalar()) fail(path, line_of(value), key, "expected a single value");
    if (is_quoted(value) && !it->second.text) {
      fail(path, line_of(value), key,
           "not a number: '" + value.Scalar() +
               "' is quoted, so it is text (write it without quotes)");
    }
    try {
      it->second.set(value.Scalar());
    } catch (const std::exception& e) {
      fail(path, line_of(value), key, e.what());
    }
  });

  for (const auto* st : {&r.x, &r.z}) {
    const std::string axis = st == &r.x ? "x" : "z";
    if (st->limit_min_counts >= st->limit_max_counts) {
      fail(path, 0, axis + ".limit_min_counts", "must be below " + axis + ".limit_max_counts");
    }
  }
  if (r.z_safe_min_counts >= r.z_safe_max_counts) {
    fail(path, 0, "z_safe_range.min_counts", "must be below z_safe_range.max_counts");
  }
  if (r.z_safe_min_counts < r.z.limit_min_counts || r.z_safe_max_counts > r.z.limit_max_counts) {
    fail(path, 0, "z_safe_range", "must lie inside z.limit_min_counts..z.limit_max_counts");
  }
  if (r.camera.wavelength_last_nm < r.camera.wavelength_first_nm) {
    fail(path, 0, "camera.wavelength_last_nm", "must not be below camera.wavelength_first_nm");
  }
  return r;
}

std::string rig_file_yaml(const RigFile& r) {
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "rig_file" << YAML::Value << YAML::DoubleQuoted << r.path;
  y << YAML::Key << "laser" << YAML::Value << YAML::Flow << YAML::BeginMap;
  y << YAML::Key << "type" << YAML::Value << r.laser_type;
  y << YAML::Key << "port" << YAML::Value << YAML::DoubleQuoted << r.laser_port;
  y << YAML::Key << "baud" << YAML::Value << r.laser_baud;
  y << YAML::Key << "resolution_bits" << YAML::Value << r.laser_resolution_bits << YAML::EndMap;
  for (const auto* st : {&r.x, &r.z}) {
    y << YAML::Key << (st == &r.x ? "x" : "z") << YAML::Value << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "type" << YAML::Value << st->type;
    y << YAML::Key << "port" << YAML::Value << YAML::DoubleQuoted << st->port;
    y << YAML::Key << "baud" << YAML::Value << st->baud;
    y << YAML::Key << "limit_min_counts" << YAML::Value << st->limit_min_counts;
    y << YAML::Key << "limit_max_counts" << YAML::Value << st->limit_max_counts;
    y << YAML::Key << "counts_per_mm" << YAML::Value << n(st->counts_per_mm) << YAML::EndMap;
  }
  const RigCamera& c = r.camera;
  y << YAML::Key << "camera" << YAML::Value << YAML::Flow << YAML::BeginMap;
  y << YAML::Key << "type" << YAML::Value << c.type;
  y << YAML::Key << "device" << YAML::Value << YAML::DoubleQuoted << c.device;
  y << YAML::Key << "pixels" << YAML::Value << c.pixels;
  y << YAML::Key << "bands" << YAML::Value << c.bands;
  y << YAML::Key << "pixel_format" << YAML::Value << c.pixel_format;
  y << YAML::Key << "line_rate_hz" << YAML::Value << n(c.line_rate_hz);
  y << YAML::Key << "exposure_us" << YAML::Value << n(c.exposure_us);
  y << YAML::Key << "wavelength_first_nm" << YAML::Value << n(c.wavelength_first_nm);
  y << YAML::Key << "wavelength_last_nm" << YAML::Value << n(c.wavelength_last_nm) << YAML::EndMap;
  y << YAML::Key << "z_safe_range" << YAML::Value << YAML::Flow << YAML::BeginMap;
  y << YAML::Key << "min_counts" << YAML::Value << r.z_safe_min_counts;
  y << YAML::Key << "max_counts" << YAML::Value << r.z_safe_max_counts << YAML::EndMap;
  y << YAML::Key << "watchdog" << YAML::Value << YAML::Flow << YAML::BeginMap;
  y << YAML::Key << "stage_poll_s" << YAML::Value << n(r.stage_poll_s);
  y << YAML::Key << "laser_publish_s" << YAML::Value << n(r.laser_publish_s);
  y << YAML::Key << "laser_silence_s" << YAML::Value << n(r.laser_silence_s);
  y << YAML::Key << "laser_invalid_s" << YAML::Value << n(r.laser_invalid_s) << YAML::EndMap;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace lf::app
