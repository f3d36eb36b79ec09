#pragma once
// `linefocus replay runs/<run>`: the run's recorded inputs through a fresh controller built from
// its config.yaml, outputs compared with the recorded ones; with --set, a what-if report.
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace lf::app {

struct RunReplayOptions {
  std::filesystem::path run_dir;
  std::vector<std::string> settings;  ///< --set key=value, applied over config.yaml
  std::optional<std::filesystem::path> out_yaml;
};

/// Exit code: 0 identical (or a what-if report), 1 a divergence without --set. Throws
/// lf::InputError for a missing or malformed config.yaml or events.jsonl.
int replay_run(const RunReplayOptions& options, std::ostream& out, std::ostream& err);

}  // namespace lf::app
