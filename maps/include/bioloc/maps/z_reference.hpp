#pragma once

#include <string>
#include <string_view>

namespace bioloc {

/// @brief What the heights of a band (z_min, z_max) are measured from.
enum class ZReference {
  Absolute,  ///< the frame's z = 0 (the OctoMap's, or the robot frame's): a fixed band
  Ground,    ///< the ground surface estimated under each cell: a band that follows terrain
};

/// @brief Parses "absolute" or "ground".
/// @throws ConfigError for anything else.
ZReference parseZReference(std::string_view text);

/// @brief "absolute" or "ground".
std::string zReferenceName(ZReference reference);

}  // namespace bioloc
