#include "run_calibration.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "calibration_file.h"
#include "config_keys.h"

namespace lf::app {

std::string sim_rig_identity(const RunConfig& cfg) {
  // FNV-1a over "key=value;" for every rig key, in table order.
  std::uint64_t h = 1469598103934665603ull;
  visit_config_keys(cfg, [&](const KeySpec& spec, const auto& field) {
    if (!spec.key.starts_with("rig.")) return;
    const std::string text = std::string(spec.key) + "=" + value_text(field) + ";";
    for (unsigned char c : text) {
      h ^= c;
      h *= 1099511628211ull;
    }
  });
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return std::string("sim twin ") + buf;
}

std::optional<CalibrationFile> read_run_calibration(RunConfig& cfg, const std::string& path,
                                                   std::vector<std::string>& warnings) {
  cfg.calibration_file = path;
  if (!std::filesystem::exists(path)) {
    cfg.calibration_status = "missing: the thesis's values";
    warnings.push_back("no calibration file " + path +
                       ": using the thesis's values (run 'linefocus calibrate all')");
    return std::nullopt;
  }
  CalibrationFile file = read_calibration_file(path);
  apply_calibration(file, cfg.controller.calibration);
  return file;
}

void check_run_calibration(RunConfig& cfg, const CalibrationFile& file, const std::string& path,
                           std::vector<std::string>& warnings) {
  const auto stale = stale_entries(file, sim_rig_identity(cfg), std::chrono::system_clock::now());
  cfg.calibration_status = stale.empty() ? "loaded" : "stale";
  for (const auto& s : stale) {
    warnings.push_back("calibration " + path + ": " + s + ": it may be stale (recalibrate)");
  }
  if (file.empty()) {
    cfg.calibration_status = "empty: the thesis's values";
    warnings.push_back("calibration file " + path + " holds no values: using the thesis's");
  }
}

std::vector<std::string> load_run_calibration(RunConfig& cfg, const std::string& path) {
  std::vector<std::string> warnings;
  if (const auto file = read_run_calibration(cfg, path, warnings)) {
    check_run_calibration(cfg, *file, path, warnings);
  }
  return warnings;
}

}  // namespace lf::app
