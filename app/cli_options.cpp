#include "cli_options.h"

#include <algorithm>
#include <climits>
#include <filesystem>

#include "cli_args.h"
#include "lf/core/input_error.h"

namespace lf::app {
namespace {

void must_exist(const std::string& what, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(what + path + ": no such file");
}

}  // namespace

CLI::Option* add_value(CLI::App& app, const std::string& name,
                       std::function<void(const std::string&)> take, const std::string& value_name,
                       const std::string& description) {
  CLI::Option* o = app.add_option(
      name,
      [take = std::move(take)](const CLI::results_t& r) {
        take(r.back());  // a repeated option: the last value
        return true;
      },
      description);
  return o->type_name(value_name)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

CLI::Option* add_text(CLI::App& app, const std::string& name, std::string& target,
                      const std::string& value_name, const std::string& description) {
  CLI::Option* o = add_value(
      app, name, [&target](const std::string& v) { target = v; }, value_name, description);
  if (!target.empty()) o->default_str(target);
  return o;
}

CLI::Option* add_text(CLI::App& app, const std::string& name, std::optional<std::string>& target,
                      const std::string& value_name, const std::string& description) {
  return add_value(
      app, name, [&target](const std::string& v) { target = v; }, value_name, description);
}

CLI::Option* add_whole(CLI::App& app, const std::string& name, int& target, int lo, int hi,
                       const std::string& value_name, const std::string& description) {
  const std::string option = name.substr(name.rfind(',') + 1);  // "-j,--jobs": --jobs
  CLI::Option* o = add_value(
      app, name,
      [&target, option, lo, hi](const std::string& v) {
        // hi INT_MAX: no upper limit but what an int holds.
        const long long n = parse_whole(option, v, lo, hi == INT_MAX ? LLONG_MAX : hi);
        target = static_cast<int>(std::min<long long>(n, INT_MAX));
      },
      value_name, description);
  return o->default_str(std::to_string(target));
}

CLI::Option* add_flag(CLI::App& app, const std::string& name, bool& target,
                      const std::string& description) {
  return app.add_flag(name, target, description);
}

CLI::Option* add_scene(CLI::App& app, std::optional<std::string>& target,
                       const std::string& description) {
  return add_value(
      app, "SCENE.yaml",
      [&target](const std::string& v) {
        must_exist("scene ", v);
        target = v;
      },
      "", description);
}

CLI::Option* add_scenes(CLI::App& app, std::vector<std::string>& target,
                        const std::string& description) {
  CLI::Option* o = app.add_option(
      "SCENE.yaml",
      [&target](const CLI::results_t& r) {
        for (const auto& v : r) must_exist("scene ", v);
        target = r;
        return true;
      },
      description);
  // Every argument left once the other positionals have theirs.
  return o->expected(1, CLI::detail::expected_max_vector_size)->allow_extra_args(true);
}

CLI::Option* add_seed(CLI::App& app, std::optional<std::uint64_t>& target,
                      const std::string& description) {
  return add_value(
             app, "--seed", [&target](const std::string& v) { target = parse_seed(v); }, "N",
             description)
      ->default_str("1");
}

CLI::Option* add_settings(CLI::App& app, std::vector<std::string>& target,
                          const std::string& description) {
  CLI::Option* o = app.add_option(
      "--set",
      [&target](const CLI::results_t& r) {
        target = r;
        return true;
      },
      description);
  return o->type_name("KEY=VALUE")->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

CLI::Option* add_controller(CLI::App& app, std::string& target, const std::string& description) {
  return add_text(app, "--controller", target, "NAME", description);
}

CLI::Option* add_calibration(CLI::App& app, std::optional<std::string>& target, CalibrationUse use,
                             const std::string& description) {
  return add_value(
      app, "--calibration",
      [&target, use](const std::string& v) {
        if (use == CalibrationUse::kReadOrNone && v == kNoCalibration) {
          target = v;
          return;
        }
        std::error_code ec;
        if (use != CalibrationUse::kUpdate && !std::filesystem::exists(v, ec)) {
          throw InputError("--calibration " + v + ": no such file" +
                           (use == CalibrationUse::kReadOrNone
                                ? " (--calibration none runs on the thesis's values)"
                                : ""));
        }
        target = v;
      },
      "FILE", description);
}

CLI::Option* add_out(CLI::App& app, std::optional<std::string>& target,
                     const std::string& value_name, const std::string& description) {
  return add_text(app, "--out", target, value_name, description);
}

CLI::Option* add_jobs(CLI::App& app, int& target, int max, const std::string& description) {
  return add_whole(app, "--jobs", target, 1, max, "N", description)->default_str("");
}

CLI::Option* add_seeds(CLI::App& app, int& target, int max, const std::string& description) {
  return add_whole(app, "--seeds", target, 1, max, "N", description);
}

CLI::Option* add_speeds(CLI::App& app, std::vector<std::string>& target,
                        const std::string& description) {
  CLI::Option* o = add_value(
      app, "--speeds",
      [&target](const std::string& v) {
        target = parse_name_list("--speeds", v, "speed", scan_speeds());
      },
      "LIST", description);
  return o->default_str(join_names(target, ","));
}

CLI::Option* add_plots(CLI::App& app, bool& target, const std::string& what,
                       const std::string& script) {
  return add_flag(app, "--plots", target,
                  "after the run, draw " + what + " with scripts/" + script +
                      ", run by the first Python that has matplotlib and numpy: "
                      "$LINEFOCUS_PYTHON when set, else python3, else /usr/bin/python3");
}

const std::vector<std::string>& scan_speeds() {
  static const std::vector<std::string> speeds{"normal", "high"};
  return speeds;
}

}  // namespace lf::app
