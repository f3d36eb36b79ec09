#pragma once
// The strict YAML reading every scene file goes through: typed values with ranges, unknown keys
// rejected, and each error one lf::InputError line "<file>:<line>: <key path>: <problem>".
// Internal to the scene loader (sim/src), not a public header.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lf/core/input_error.h"
#include "lf/sim/scene.h"
#include "lf/sim/scene_generators.h"

namespace lf::sim::scene_yaml {

struct Context {
  std::string file;
  std::filesystem::path dir;  // relative image paths start here
};

inline std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

[[noreturn]] inline void fail(const Context& ctx, const YAML::Mark& mark, const std::string& path,
                       const std::string& problem) {
  std::string msg = ctx.file;
  if (mark.line >= 0) msg += ":" + std::to_string(mark.line + 1);
  msg += ": " + (path.empty() ? std::string() : path + ": ") + problem;
  std::replace(msg.begin(), msg.end(), '\n', ' ');  // keys and YAML text may hold newlines
  std::replace(msg.begin(), msg.end(), '\r', ' ');
  throw lf::InputError(msg);
}

inline std::string describe(const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) return "nothing";
  return "'" + n.Scalar() + "'";
}

inline std::string join_path(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

inline std::string item_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

enum class Range { kAny, kPositive, kNonNegative, kFraction /* [0, 1] */, kOpenFraction };

/// Every scene number is a length in mm, an angle in degrees or a relative factor: none means
/// anything beyond 100 m, and below that sums of coordinates stay exact to far below a
/// micrometre and heights fit a float.
inline constexpr double kMaxMagnitude = 1e5;

inline double as_number(const Context& ctx, const YAML::Node& n, const std::string& path,
                 Range range = Range::kAny) {
  // A quoted "10" is a string in YAML; accepting it would hide a typo'd type.
  double v = 0.0;
  if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<double>::decode(n, v)) {
    fail(ctx, n.Mark(), path, "expected a number, got " + describe(n));
  }
  if (!std::isfinite(v)) fail(ctx, n.Mark(), path, "must be finite, got " + n.Scalar());
  if (std::abs(v) > kMaxMagnitude) {
    fail(ctx, n.Mark(), path,
         "must be within +-" + fmt(kMaxMagnitude) + " (got " + n.Scalar() + ")");
  }
  const bool ok = range == Range::kAny || (range == Range::kPositive && v > 0.0) ||
                  (range == Range::kNonNegative && v >= 0.0) ||
                  (range == Range::kFraction && v >= 0.0 && v <= 1.0) ||
                  (range == Range::kOpenFraction && v > 0.0 && v < 1.0);
  if (!ok) {
    static constexpr const char* kWhat[] = {"", "must be > 0", "must be >= 0", "must be in [0, 1]",
                                            "must be in (0, 1)"};
    fail(ctx, n.Mark(), path,
         std::string(kWhat[static_cast<int>(range)]) + " (got " + fmt(v) + ")");
  }
  return v;
}

inline std::string as_string(const Context& ctx, const YAML::Node& n, const std::string& path) {
  if (!n.IsScalar()) fail(ctx, n.Mark(), path, "expected a string, got " + describe(n));
  return n.Scalar();
}

inline bool as_bool(const Context& ctx, const YAML::Node& n, const std::string& path) {
  bool v = false;
  if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<bool>::decode(n, v)) {
    fail(ctx, n.Mark(), path, "expected true or false, got " + describe(n));
  }
  return v;
}

inline std::uint64_t as_seed(const Context& ctx, const YAML::Node& n, const std::string& path) {
  long long v = 0;
  if (!n.IsScalar() || n.Tag() == "!" || !YAML::convert<long long>::decode(n, v) || v < 0) {
    fail(ctx, n.Mark(), path, "expected a non-negative integer, got " + describe(n));
  }
  return static_cast<std::uint64_t>(v);
}

/// [a, b] of two numbers.
inline std::pair<double, double> as_pair(const Context& ctx, const YAML::Node& n,
                                  const std::string& path) {
  if (!n.IsSequence() || n.size() != 2) {
    fail(ctx, n.Mark(), path, "expected a list of two numbers [a, b], got " + describe(n));
  }
  return {as_number(ctx, n[0], item_path(path, 0)), as_number(ctx, n[1], item_path(path, 1))};
}

inline std::pair<double, double> as_range(const Context& ctx, const YAML::Node& n,
                                   const std::string& path) {
  const auto r = as_pair(ctx, n, path);
  if (!(r.first < r.second)) {
    fail(ctx, n.Mark(), path,
         "empty range [" + fmt(r.first) + ", " + fmt(r.second) +
             "]: the second value must be larger");
  }
  return r;
}

inline YAML::Node as_list(const Context& ctx, const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence()) fail(ctx, n.Mark(), path, "expected a list, got " + describe(n));
  return n;
}

/// A mapping whose keys are checked against the allowed set on construction.
class MapReader {
 public:
  MapReader(const Context& ctx, const YAML::Node& node, std::string path,
            std::initializer_list<std::string_view> allowed)
      : ctx_(ctx), node_(node), path_(std::move(path)) {
    std::string expected;
    for (std::string_view k : allowed) expected += (expected.empty() ? "" : ", ") + std::string(k);
    if (!node.IsMap()) {
      fail(ctx, node.Mark(), path_.empty() ? "(top level)" : path_,
           "expected a mapping (keys: " + expected + "), got " + describe(node));
    }
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : describe(kv.first);
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        fail(ctx, kv.first.Mark(), join_path(path_, key),
             "unknown key (expected one of: " + expected + ")");
      }
      if (!seen.insert(key).second)
        fail(ctx, kv.first.Mark(), join_path(path_, key), "duplicate key");
    }
  }

  bool has(std::string_view key) const { return node_[std::string(key)].IsDefined(); }
  std::string path(std::string_view key) const { return join_path(path_, key); }
  YAML::Node get(std::string_view key) const { return node_[std::string(key)]; }
  YAML::Node require(std::string_view key) const {
    if (!has(key)) fail(ctx_, node_.Mark(), path(key), "missing required key");
    return get(key);
  }
  /// Required when def is empty.
  double number(std::string_view key, std::optional<double> def, Range range = Range::kAny) const {
    if (!has(key) && def) return *def;
    return as_number(ctx_, require(key), path(key), range);
  }
  std::uint8_t material(std::string_view key, const std::vector<Material>& listed) const;

  const Context& ctx() const { return ctx_; }
  const YAML::Node& node() const { return node_; }

 private:
  const Context& ctx_;
  YAML::Node node_;
  std::string path_;
};

inline std::uint8_t MapReader::material(std::string_view key, const std::vector<Material>& listed) const {
  const YAML::Node n = require(key);
  const std::string name = as_string(ctx_, n, path(key));
  for (std::size_t i = 0; i < listed.size(); ++i) {
    if (listed[i].name == name) return static_cast<std::uint8_t>(i);
  }
  try {
    builtin_material(name);  // unknown: its message lists the known names
  } catch (const lf::InputError& e) {
    fail(ctx_, n.Mark(), path(key), e.what());
  }
  fail(ctx_, n.Mark(), path(key), "material '" + name + "' is not in the scene's materials list");
}

/// The height generator a scene's `height:` map describes (scene_generator_parser.cpp).
HeightGenerator parse_generator(const Context& ctx, const YAML::Node& n, const Scene& s);

}  // namespace lf::sim::scene_yaml
