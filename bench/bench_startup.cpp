// What starting the program costs: `linefocus --help` and a metrics-only lego scan, as whole
// processes (wall clock, the child's time included). The program loads only the libraries it
// uses: PNG files go through libspng, not the OpenCV image-file module, which pulls in GDAL,
// GDCM, HEIF, poppler and HDF5 (152 shared libraries and 0.11 s for --help with it, 40 and
// 0.01 s without, on the 2-core EPYC of the README).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

void run_process(benchmark::State& state, const std::string& args) {
  const std::string command = std::string("'") + LF_LINEFOCUS_BIN + "' " + args + " >/dev/null 2>&1";
  for (auto _ : state) {
    const int rc = std::system(command.c_str());
    if (rc != 0) {
      state.SkipWithError(("exit status " + std::to_string(rc) + ": " + command).c_str());
      return;
    }
  }
}

void BM_StartupHelp(benchmark::State& state) { run_process(state, "--help"); }
BENCHMARK(BM_StartupHelp)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StartupScanLegoNoCube(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "linefocus-bench-startup";
  std::filesystem::remove_all(dir);
  run_process(state, std::string("scan '") + LF_SOURCE_DIR +
                         "/scenes/lego.yaml' --no-cube --calibration none --force --out '" +
                         (dir / "run").string() + "'");
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_StartupScanLegoNoCube)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
