#pragma once
// Writes a run's files as the run goes: lines.csv, the ENVI cube and the quicklook.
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

class RunWriter final : public sim::LineSink {
 public:
  RunWriter(const RunFolder& folder, const sim::CameraParams& camera, bool cube,
            const std::string& description);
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
};

}  // namespace lf::app
