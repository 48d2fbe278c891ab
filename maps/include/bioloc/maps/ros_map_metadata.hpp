#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace bioloc {

/// @brief How map_server turns pixel values into occupancy (the YAML key `mode`).
enum class RosMapMode {
  Trinary,  ///< thresholds give occupied / free / unknown (map_server's default)
  Scale,    ///< map_server keeps graded values between the thresholds; a trinary grid
            ///< cannot, so this classifies exactly like Trinary
  Raw,      ///< the (possibly negated) 8-bit value is an occupancy percentage, > 100 unknown
};

/// @brief The contents of a ROS map_server map YAML file, validated.
struct RosMapMetadata {
  std::filesystem::path image;    ///< the image file, resolved against the YAML's folder
  std::size_t image_line = 0;     ///< 1-based line of the `image` key (for error messages)
  double resolution = 0.0;        ///< metres per pixel, in [kMinMapResolution, kMaxMapResolution]
  double origin_x = 0.0;          ///< metres, world x of the lower-left pixel's corner (|x| <= 1e8)
  double origin_y = 0.0;          ///< metres, world y of the lower-left pixel's corner (|y| <= 1e8)
  bool negate = false;            ///< whether white means occupied
  double occupied_thresh = 0.65;  ///< occupancy probability above which a pixel is occupied
  double free_thresh = 0.196;     ///< occupancy probability below which a pixel is free
  RosMapMode mode = RosMapMode::Trinary;
};

/// @brief Parses map YAML text.
///
/// Required keys: image, resolution (in [1e-4, 100] m per cell: kMinMapResolution,
/// kMaxMapResolution), origin [x, y, yaw] with |x|, |y| <= 1e8 m (kMaxMapOriginMagnitude)
/// and yaw = 0 (within 1e-9; rotated maps are rejected because our grids are
/// axis-aligned). Optional: negate (0/1 or a YAML boolean, default 0), occupied_thresh
/// (0.65), free_thresh (0.196), both in [0, 1] with free_thresh <= occupied_thresh, and mode
/// (trinary | scale | raw). Other keys are ignored; a key given twice is an error at the
/// second one.
/// @param source the YAML file's name, used in error messages.
/// @param base_dir the folder a relative `image` is resolved against.
/// @throws InputError "source:line: what", or "source: missing key 'k'".
RosMapMetadata parseRosMapMetadata(std::string_view yaml_text, const std::string& source,
                                   const std::filesystem::path& base_dir);

/// @brief Reads and parses a map YAML file; see parseRosMapMetadata.
RosMapMetadata readRosMapMetadata(const std::filesystem::path& yaml_path);

}  // namespace bioloc
