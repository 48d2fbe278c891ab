#include "bioloc/maps/map_loader.hpp"

#include <cctype>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/octomap_slicer.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "bioloc/maps/ros_map_metadata.hpp"

namespace bioloc {
namespace {

std::string extensionOf(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

bool isOctomapPath(const std::filesystem::path& path) {
  const std::string ext = extensionOf(path);
  return ext == ".bt" || ext == ".ot";
}

std::vector<std::filesystem::path> mapFiles(const std::filesystem::path& path) {
  const std::string ext = extensionOf(path);
  if (ext == ".yaml" || ext == ".yml") return {path, readRosMapMetadata(path).image};
  return {path};
}

OccupancyGrid loadMap(const std::filesystem::path& path, const MapLoadOptions& options) {
  const std::string ext = extensionOf(path);
  if (ext == ".yaml" || ext == ".yml") {
    if (options.z_min || options.z_max || options.resolution != 0.0 ||
        options.z_reference != ZReference::Absolute) {
      throw InputError(path.string(),
                       "a height band, slice resolution or ground reference applies to OctoMap "
                       "maps (.bt, .ot) only, not to a ROS map");
    }
    return loadRosMap(path);
  }
  if (isOctomapPath(path)) {
    if (!options.z_min || !options.z_max) {
      throw InputError(path.string(),
                       "an OctoMap is sliced over a height band: give z_min and z_max "
                       "(--z-min, --z-max, metres in the map's frame)");
    }
    return loadOctomapSlice(path, {*options.z_min, *options.z_max, options.resolution,
                                   options.z_reference, options.ground});
  }
  throw InputError(path.string(), "unknown map format '" + ext +
                                      "': expected a ROS map (.yaml) or an OctoMap (.bt, .ot)");
}

}  // namespace bioloc
