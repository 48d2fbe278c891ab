#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/maps/ground_surface.hpp"
#include "bioloc/maps/z_reference.hpp"

namespace bioloc {

/// @brief How to turn a map file into an OccupancyGrid.
struct MapLoadOptions {
  std::optional<double> z_min;  ///< metres: bottom of the height band (OctoMaps; required)
  std::optional<double> z_max;  ///< metres: top of the height band (OctoMaps; required)
  double resolution = 0.0;      ///< metres per cell of an OctoMap slice; 0: the tree's own
  /// OctoMaps: whether the band is in the map's frame or above the estimated ground.
  ZReference z_reference = ZReference::Absolute;
  GroundSurfaceParams ground = {};  ///< OctoMaps with ZReference::Ground: the ground estimate
};

/// @brief Whether a path names an OctoMap file (extension .bt or .ot).
bool isOctomapPath(const std::filesystem::path& path);

/// @brief The files a map path stands for: a ROS map's YAML and the image it names, or
/// the OctoMap file. Reads only the YAML (InputError if it is bad): commands note these as
/// their inputs before any work, so no output can replace them.
std::vector<std::filesystem::path> mapFiles(const std::filesystem::path& path);

/// @brief Loads a 2D map: a ROS map (.yaml / .yml, see loadRosMap) or a height band of an
/// OctoMap (.bt / .ot, see loadOctomapSlice).
/// @throws InputError naming the file: unknown extension, bad file, an OctoMap without a
/// height band, or a band, resolution or ground reference given for a ROS map (it would
/// have no effect).
/// ConfigError for an invalid band or resolution.
OccupancyGrid loadMap(const std::filesystem::path& path, const MapLoadOptions& options = {});

}  // namespace bioloc
