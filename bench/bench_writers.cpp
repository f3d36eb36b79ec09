// What the crash-safe writers cost per camera line: the cube's line with its header rewritten
// after it (lf/log/envi_writer.h), and the event log's records.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "lf/log/envi_writer.h"
#include "lf/log/event_log_writer.h"

namespace {

namespace fs = std::filesystem;

fs::path bench_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() / (std::string(name) + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// One cube line of pixels x bands: the raw write plus the header's rewrite and rename.
void BM_EnviAppendLine(benchmark::State& state) {
  const int pixels = static_cast<int>(state.range(0)), bands = static_cast<int>(state.range(1));
  const fs::path dir = bench_dir("lf_bench_envi_");
  std::vector<double> wavelengths(static_cast<std::size_t>(bands));
  std::iota(wavelengths.begin(), wavelengths.end(), 400.0);
  const std::vector<std::uint16_t> line(static_cast<std::size_t>(pixels * bands), 1234);
  std::optional<lf::EnviWriter> cube;
  for (auto _ : state) {
    // A new cube every 256 lines keeps the file small: the cost measured is the writer's, not the
    // disk's as it fills.
    if (!cube || cube->lines() == 256) {
      state.PauseTiming();
      cube.reset();
      cube.emplace((dir / "cube").string(), pixels, bands, wavelengths, "bench");
      state.ResumeTiming();
    }
    cube->append_line(line);
  }
  cube.reset();
  fs::remove_all(dir);
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(line.size() * 2));
}
BENCHMARK(BM_EnviAppendLine)->Args({1600, 160})->Args({1600, 40})->Args({400, 8});

// One event record (a laser reading and an empty output) through the event log.
void BM_EventLogRecord(benchmark::State& state) {
  const fs::path dir = bench_dir("lf_bench_events_");
  {
    lf::EventLogWriter log((dir / "events.jsonl").string());
    lf::DisplacementSample s;
    s.status = lf::DistanceStatus::kValid;
    s.distance_mm = 71.25;
    const lf::Output out;
    std::int64_t t = 0;
    for (auto _ : state) {
      s.t_sample = lf::Time(std::chrono::nanoseconds(t += 1333333));
      s.t_arrival = s.t_sample;
      log.record(lf::Input(s), out);
    }
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_EventLogRecord);

}  // namespace
