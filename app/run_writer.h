#pragma once
// Writes a run's files as the run goes: lines.csv, the ENVI cube and the quicklook.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "lf/log/envi_writer.h"
#include "lf/sim/line_record.h"
#include "lf/sim/quicklook.h"
#include "lf/sim/rig_config.h"
#include "lf/sim/run_metrics.h"
#include "lf/sim/sim_harness.h"
#include "run_folder.h"

namespace lf::app {

/// What the cube's header records of the run beside the camera (`linefocus scene`, ...). No
/// date: two runs of one scene, config and seed write the same header.
struct CubeRunInfo {
  std::string scene;
  std::string controller;
  std::string speed;
  std::uint64_t seed = 0;
};

class RunWriter final : public sim::LineSink {
 public:
  RunWriter(const RunFolder& folder, const sim::CameraParams& camera, bool cube,
            const std::string& description, CubeRunInfo info = {});
  ~RunWriter() override;
  void on_line(const sim::LineRecord& record, std::span<const std::uint16_t> bil) override;
  /// Writes refocus.csv, prerun.yaml, metrics.yaml, finishes the cube and quicklook.
  sim::RunMetrics finish(const sim::RunResult& result);

 private:
  const RunFolder& folder_;
  std::FILE* lines_csv_ = nullptr;
  std::unique_ptr<EnviWriter> cube_;
  std::unique_ptr<sim::Quicklook> quicklook_;
  int pixels_ = 0, bands_ = 0, binning_ = 1;
  std::vector<std::uint16_t> binned_;  ///< one binned line, reused
  sim::MetricsAccumulator metrics_;
  EnviMetadata cube_metadata_;
  std::int64_t cube_lines_ = 0;
  double first_cube_x_mm_ = 0.0, last_cube_x_mm_ = 0.0;  ///< scan positions of the cube's lines
};

}  // namespace lf::app
