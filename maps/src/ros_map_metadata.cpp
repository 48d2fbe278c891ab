#include "bioloc/maps/ros_map_metadata.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/core/map_limits.hpp"

namespace bioloc {
namespace {

constexpr double kMaxYaw = 1e-9;

/// 1-based line of a node, or 0 when yaml-cpp has no position for it.
std::size_t lineOf(const YAML::Node& node) {
  if (!node.IsDefined()) {
    return 0;  // a missing key has no node, so no position
  }
  const YAML::Mark mark = node.Mark();
  return mark.is_null() || mark.line < 0 ? 0 : static_cast<std::size_t>(mark.line) + 1;
}

class MetadataParser {
 public:
  MetadataParser(const YAML::Node& root, const std::string& source)
      : root_(root), source_(source) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    throw InputError(source_, lineOf(node), what);
  }

  [[nodiscard]] YAML::Node required(const char* key) const {
    const YAML::Node node = root_[key];
    if (!node.IsDefined() || node.IsNull()) {
      throw InputError(source_, std::string("missing key '") + key + "'");
    }
    return node;
  }

  [[nodiscard]] double number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) {
      fail(node, what + " must be a number");
    }
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::BadConversion&) {
      fail(node, what + " must be a number, found '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) {
      fail(node, what + " must be finite, found '" + node.Scalar() + "'");
    }
    return value;
  }

  /// A finite number within [min, max] (`what` names it in the messages).
  [[nodiscard]] double bounded(const YAML::Node& node, const std::string& what, double min,
                               double max, const char* unit) const {
    const double value = number(node, what);
    if (value < min || value > max) {
      char range[120];
      std::snprintf(range, sizeof range, " must lie in [%g, %g] %s, found ", min, max, unit);
      fail(node, what + range + node.Scalar());
    }
    return value;
  }

  /// yaml-cpp keeps every entry of a mapping, but root[key] finds only the first: a
  /// repeated key would silently lose its second value.
  void rejectDuplicateKeys() const {
    std::map<std::string, std::size_t> first_line;
    for (const auto& kv : root_) {
      if (!kv.first.IsScalar()) continue;  // not a key map_server reads: ignored, as others
      const auto [it, inserted] = first_line.emplace(kv.first.Scalar(), lineOf(kv.first));
      if (!inserted) {
        fail(kv.first, "duplicate key '" + kv.first.Scalar() + "' (first given at line " +
                           std::to_string(it->second) + ")");
      }
    }
  }

  [[nodiscard]] double threshold(const char* key, double fallback) const {
    const YAML::Node node = root_[key];
    if (!node.IsDefined() || node.IsNull()) {
      return fallback;
    }
    const double value = number(node, std::string("'") + key + "'");
    if (value < 0.0 || value > 1.0) {
      fail(node, std::string("'") + key + "' must lie in [0, 1], found " + node.Scalar());
    }
    return value;
  }

  [[nodiscard]] bool negate() const {
    const YAML::Node node = root_["negate"];
    if (!node.IsDefined() || node.IsNull()) {
      return false;
    }
    if (node.IsScalar()) {
      try {
        const int value = node.as<int>();
        if (value == 0 || value == 1) {
          return value == 1;
        }
      } catch (const YAML::BadConversion&) {
        try {
          return node.as<bool>();
        } catch (const YAML::BadConversion&) {
        }
      }
    }
    fail(node, "'negate' must be 0 or 1, found '" + (node.IsScalar() ? node.Scalar() : "") + "'");
  }

  [[nodiscard]] RosMapMode mode() const {
    const YAML::Node node = root_["mode"];
    if (!node.IsDefined() || node.IsNull()) {
      return RosMapMode::Trinary;
    }
    const std::string text = node.IsScalar() ? node.Scalar() : std::string();
    if (text == "trinary") {
      return RosMapMode::Trinary;
    }
    if (text == "scale") {
      return RosMapMode::Scale;
    }
    if (text == "raw") {
      return RosMapMode::Raw;
    }
    fail(node, "'mode' must be trinary, scale or raw, found '" + text + "'");
  }

 private:
  const YAML::Node& root_;
  const std::string& source_;
};

}  // namespace

RosMapMetadata parseRosMapMetadata(std::string_view yaml_text, const std::string& source,
                                   const std::filesystem::path& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    const std::size_t line = e.mark.is_null() ? 0 : static_cast<std::size_t>(e.mark.line) + 1;
    throw InputError(source, line, "invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) {
    throw InputError(source, "not a map YAML file (expected a key: value mapping)");
  }
  const YAML::Node& const_root = root;
  const MetadataParser parser(const_root, source);
  parser.rejectDuplicateKeys();
  RosMapMetadata meta;

  const YAML::Node image = parser.required("image");
  if (!image.IsScalar() || image.Scalar().empty()) {
    parser.fail(image, "'image' must be a non-empty file name");
  }
  const std::filesystem::path image_path(image.Scalar());
  meta.image = image_path.is_absolute() ? image_path : base_dir / image_path;
  meta.image_line = lineOf(image);

  // 1e9 m per cell overflowed the pose cells' int sizes; 1e-9 left them on one cell.
  const YAML::Node resolution = parser.required("resolution");
  meta.resolution = parser.bounded(resolution, "'resolution'", kMinMapResolution, kMaxMapResolution,
                                   "m per cell");

  const YAML::Node origin = parser.required("origin");
  if (!origin.IsSequence() || origin.size() != 3) {
    parser.fail(origin, "'origin' must be a list [x, y, yaw]");
  }
  meta.origin_x =
      parser.bounded(origin[0], "origin x", -kMaxMapOriginMagnitude, kMaxMapOriginMagnitude, "m");
  meta.origin_y =
      parser.bounded(origin[1], "origin y", -kMaxMapOriginMagnitude, kMaxMapOriginMagnitude, "m");
  const double yaw = parser.number(origin[2], "origin yaw");
  if (std::abs(yaw) > kMaxYaw) {
    parser.fail(origin[2], "origin yaw is " + origin[2].Scalar() +
                               ": rotated maps are not supported (grids are axis-aligned); "
                               "the yaw must be 0");
  }

  meta.negate = parser.negate();
  meta.occupied_thresh = parser.threshold("occupied_thresh", meta.occupied_thresh);
  meta.free_thresh = parser.threshold("free_thresh", meta.free_thresh);
  if (meta.free_thresh > meta.occupied_thresh) {
    parser.fail(const_root["free_thresh"], "'free_thresh' must not exceed 'occupied_thresh'");
  }
  meta.mode = parser.mode();
  return meta;
}

RosMapMetadata readRosMapMetadata(const std::filesystem::path& yaml_path) {
  std::ifstream in(yaml_path, std::ios::binary);
  if (!in) {
    throw InputError(yaml_path.string(), "cannot open map YAML file");
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    throw InputError(yaml_path.string(), "error while reading map YAML file");
  }
  return parseRosMapMetadata(text, yaml_path.string(), yaml_path.parent_path());
}

}  // namespace bioloc
