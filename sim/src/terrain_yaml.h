#pragma once
// Parsing of `height: {generator: terrain, ...}` (terrain_generator_parser.cpp). Internal to the
// scene loader (sim/src), not a public header.
#include "scene_yaml.h"

namespace lf::sim::scene_yaml {

/// The terrain a `height:` map with `generator: terrain` describes: the keys it gives, the rest
/// drawn from its seed (lf/sim/terrain_generator.h), each checked against its range.
HeightGenerator parse_terrain(const Context& ctx, const YAML::Node& n, const Scene& s);

}  // namespace lf::sim::scene_yaml
