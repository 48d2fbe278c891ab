#pragma once

#include <array>
#include <cstdint>
#include <filesystem>

#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/maps/pgm_io.hpp"
#include "bioloc/maps/ros_map_metadata.hpp"

namespace bioloc {

/// @brief The occupancy of every 8-bit pixel value under a map's negate, thresholds and mode.
///
/// map_server semantics: p = (255 - value) / 255, or value / 255 when negated; p >
/// occupied_thresh is Occupied, p < free_thresh is Free, anything else Unknown. In Raw mode the
/// (negated) value v is a percentage: v <= 100 is classified by p = v / 100 against the same
/// thresholds, v > 100 is Unknown.
std::array<Occupancy, 256> pixelClassification(const RosMapMetadata& meta);

/// @brief Builds the grid a map image describes: image row 0 (the top) becomes the grid's top
/// row. Samples of images whose maxval is not 255 are first rescaled to 0..255.
OccupancyGrid occupancyFromImage(const PgmImage& image, const RosMapMetadata& meta);

/// @brief Loads a ROS map_server map (YAML + PGM image).
/// @throws InputError naming the YAML or image file and, where known, the line.
OccupancyGrid loadRosMap(const std::filesystem::path& yaml_path);

/// @brief Saves a map as map_server YAML + PGM, readable by loadRosMap and by ROS.
///
/// Writes yaml_path and `<yaml stem>.pgm` beside it: a P5 image with 254 for Free, 0 for
/// Occupied and 205 for Unknown, and the keys image, resolution, origin [x, y, 0], negate 0,
/// occupied_thresh 0.65, free_thresh 0.196, mode trinary. Numbers are written in their
/// shortest round-trip form, so loading gives back the same geometry bit for bit.
/// @throws InputError naming the file that could not be written (or when the map is empty).
void saveRosMap(const OccupancyGrid& map, const std::filesystem::path& yaml_path);

}  // namespace bioloc
