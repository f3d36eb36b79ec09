#pragma once
// The twin's random streams, one per model and all listed here: each draws from its own stream,
// seeded by the run's seed and the stream's id, so that what one model draws (rendering a cube or
// not, probing sharpness or not, capturing a focus sweep) never moves another model's draws.
#include <cstdint>
#include <random>

namespace lf::sim {

enum class RandomStream : std::uint32_t {
  kLaser = 1,
  kCamera = 2,
  kTiming = 3,  ///< the harness's tick jitter
  kFocusCapture = 0xf0c5,
  kLineProbe = 0x5a4e,
};

inline std::mt19937_64 random_stream(std::uint64_t seed, RandomStream id) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(id)};
  return std::mt19937_64(seq);
}

}  // namespace lf::sim
