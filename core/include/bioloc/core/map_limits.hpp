#pragma once

#include <string>

#include "bioloc/core/grid.hpp"

namespace bioloc {

/// @brief Smallest map resolution bioloc accepts, metres per cell (0.1 mm). Below it a map
/// of any useful extent exceeds kMaxMapCells, and a map of few cells is smaller than one
/// pose cell (the network then sits on one cell at the origin).
inline constexpr double kMinMapResolution = 1e-4;
/// @brief Largest map resolution bioloc accepts, metres per cell. A LiDAR cannot place a
/// wall within a 100 m cell; `resolution: 1e9` is a typo, not a map.
inline constexpr double kMaxMapResolution = 100.0;
/// @brief Largest |origin x| and |origin y| of a map, metres: 1e8 m, beyond any frame on
/// Earth (the equator is 4e7 m long; UTM coordinates stay below 1e7 m).
inline constexpr double kMaxMapOriginMagnitude = 1e8;
/// @brief Largest map bioloc builds or loads, in cells: 2^27 (134 M cells, e.g. 1.1 km x
/// 1.1 km at 0.1 m or 230 m x 230 m at 0.02 m). Loading takes about 13 bytes per cell and
/// localizing with both localizers about 27 (docs/ROBUSTNESS.md, "Memory and time
/// budget"), so the limit stands for 1.7-3.6 GB: a larger map is refused before anything
/// is allocated rather than failing later with std::bad_alloc.
inline constexpr double kMaxMapCells = 134217728.0;

/// @brief Checks a map grid a localizer is built on: a resolution in [kMinMapResolution,
/// kMaxMapResolution] and an origin within kMaxMapOriginMagnitude (ConfigError), and at
/// most kMaxMapCells cells (ResourceLimitError). Each message names `who` and the sizes.
void checkMapGeometry(const GridGeometry& geometry, const std::string& who);

}  // namespace bioloc
