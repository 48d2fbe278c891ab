#include "bioloc/core/map_limits.hpp"

#include <cmath>
#include <cstdio>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

std::string describe(const GridGeometry& g) {
  char text[200];
  std::snprintf(text, sizeof text, "a map of %d x %d cells at %.6g m per cell, origin (%.6g, %.6g)",
                g.width, g.height, g.resolution, g.origin_x, g.origin_y);
  return text;
}

}  // namespace

void checkMapGeometry(const GridGeometry& g, const std::string& who) {
  if (!(g.resolution >= kMinMapResolution && g.resolution <= kMaxMapResolution)) {
    char range[80];
    std::snprintf(range, sizeof range, "[%g, %g]", kMinMapResolution, kMaxMapResolution);
    throw ConfigError(who + ": " + describe(g) + ": the resolution must lie in " + range +
                      " m per cell");
  }
  const auto sane = [](double v) {
    return std::isfinite(v) && std::abs(v) <= kMaxMapOriginMagnitude;
  };
  if (!sane(g.origin_x) || !sane(g.origin_y)) {
    throw ConfigError(who + ": " + describe(g) + ": the origin must be finite and within " +
                      "+-1e8 m");
  }
  if (g.width <= 0 || g.height <= 0) {
    throw ConfigError(who + ": " + describe(g) + ": the map is empty");
  }
  if (static_cast<double>(g.width) * static_cast<double>(g.height) > kMaxMapCells) {
    throw ResourceLimitError(who + ": " + describe(g) + " exceeds the limit of 134217728 cells");
  }
}

}  // namespace bioloc
