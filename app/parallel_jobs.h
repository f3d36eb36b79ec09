#pragma once
// Runs n independent jobs on a few threads. Each job writes only its own result slot, so the
// results come out in job order whatever the threads do: runs stay deterministic.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace lf::app {

/// Threads to use for n jobs: `requested` if > 0, else the machine's cores; never more than n.
inline int job_threads(std::size_t n, int requested) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t want = requested > 0 ? static_cast<std::size_t>(requested) : cores;
  return static_cast<int>(std::max<std::size_t>(1, std::min(n, want)));
}

/// Calls job(index, thread) for every index in [0, n) on `threads` threads (the caller's thread
/// is thread 0). job must not throw.
template <typename Job>
void run_parallel(std::size_t n, int threads, Job job) {
  std::atomic<std::size_t> next{0};
  auto worker = [&](int thread) {
    for (std::size_t i = next++; i < n; i = next++) job(i, thread);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
}

}  // namespace lf::app
