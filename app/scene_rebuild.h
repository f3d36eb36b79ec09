#pragma once
// `linefocus replay --to-scene runs/<run> -o scenes/<name>.yaml`: the surface profile rebuilt
// from a run's laser samples and stage positions (lf::rebuild_surface_profile), written as a
// scene with a `profile` height generator that `linefocus scan` can scan again in closed loop.
#include <filesystem>
#include <ostream>

namespace lf::app {

/// Writes the scene and checks that it loads. Throws lf::InputError for a bad run folder.
void rebuild_scene(const std::filesystem::path& run_dir, const std::filesystem::path& scene_path,
                   std::ostream& out);

}  // namespace lf::app
