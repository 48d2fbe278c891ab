#include "bioloc/maps/log_odds_mapper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/map_size_limit.hpp"
#include "bioloc/maps/ray_caster.hpp"

namespace bioloc {
namespace {

void validate(const LogOddsMapperParams& p) {
  if (!(p.resolution > 0.0) || !std::isfinite(p.resolution)) {
    throw ConfigError("mapping resolution must be a positive number of metres");
  }
  if (!(p.max_range > 0.0)) {
    throw ConfigError("mapping max_range must be positive");
  }
  if (!(p.hit_log_odds > 0.0) || !(p.miss_log_odds < 0.0)) {
    throw ConfigError("mapping needs hit_log_odds > 0 and miss_log_odds < 0");
  }
  if (!(p.free_probability < p.occupied_probability)) {
    throw ConfigError("mapping needs free_probability < occupied_probability");
  }
}

bool usable(const LaserScan& scan, std::size_t i, double max_range) {
  return scan.isValid(i) && scan.ranges[i] <= max_range;
}

// Sensor position and endpoint of beam i in the world.
struct Beam {
  double x0, y0, x1, y1;
};

// A reading that ends exactly on a cell face (as exact ray casts do) hit the cell behind
// that face, so the endpoint is pushed a thousandth of a cell along the beam.
Beam beamInWorld(const PosedScan& s, std::size_t i, double resolution) {
  const Pose2D sensor = compose(s.robot_pose, s.scan.sensor_offset);
  const double a = sensor.theta + s.scan.angle(i);
  const double r = s.scan.ranges[i] + 1e-3 * resolution;
  return {sensor.x, sensor.y, sensor.x + r * std::cos(a), sensor.y + r * std::sin(a)};
}

GridGeometry boundingGeometry(const std::vector<PosedScan>& scans, const LogOddsMapperParams& p) {
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  const auto extend = [&](double x, double y) {
    min_x = std::min(min_x, x);
    min_y = std::min(min_y, y);
    max_x = std::max(max_x, x);
    max_y = std::max(max_y, y);
  };
  std::size_t beams = 0;
  for (const PosedScan& s : scans) {
    for (std::size_t i = 0; i < s.scan.ranges.size(); ++i) {
      if (!usable(s.scan, i, p.max_range)) {
        continue;
      }
      const Beam b = beamInWorld(s, i, p.resolution);
      extend(b.x0, b.y0);
      extend(b.x1, b.y1);
      ++beams;
    }
  }
  if (beams == 0) {
    throw InputError("scans", "no usable laser beam to build a map from");
  }
  GridGeometry g;
  g.resolution = p.resolution;
  // Snap the origin to a multiple of the resolution so maps of one place line up.
  g.origin_x = std::floor((min_x - p.margin) / p.resolution) * p.resolution;
  g.origin_y = std::floor((min_y - p.margin) / p.resolution) * p.resolution;
  const double width = std::ceil((max_x + p.margin - g.origin_x) / p.resolution);
  const double height = std::ceil((max_y + p.margin - g.origin_y) / p.resolution);
  checkMapSize(width, height, "scans");  // before the int conversion can overflow
  g.width = static_cast<int>(width);
  g.height = static_cast<int>(height);
  return g;
}

}  // namespace

OccupancyGrid buildOccupancyMap(const std::vector<PosedScan>& scans,
                                const LogOddsMapperParams& params) {
  validate(params);
  const GridGeometry g = boundingGeometry(scans, params);
  std::vector<float> log_odds(g.size(), 0.0f);
  std::vector<std::uint8_t> seen(g.size(), 0);
  const auto add = [&](CellIndex c, double delta) {
    const std::size_t k = g.offset(c);
    const double v = std::clamp(log_odds[k] + delta, -params.clamp_log_odds, params.clamp_log_odds);
    log_odds[k] = static_cast<float>(v);
    seen[k] = 1;
  };

  for (const PosedScan& s : scans) {
    for (std::size_t i = 0; i < s.scan.ranges.size(); ++i) {
      if (!usable(s.scan, i, params.max_range)) {
        continue;
      }
      const Beam b = beamInWorld(s, i, params.resolution);
      const CellIndex end = g.worldToCell(b.x1, b.y1);
      traverseSegment(g, b.x0, b.y0, b.x1, b.y1, [&](CellIndex c) {
        if (c == end) {
          return false;
        }
        add(c, params.miss_log_odds);
        return true;
      });
      if (g.contains(end)) {
        add(end, params.hit_log_odds);
      }
    }
  }

  const double occ_lo = std::log(params.occupied_probability / (1.0 - params.occupied_probability));
  const double free_lo = std::log(params.free_probability / (1.0 - params.free_probability));
  OccupancyGrid map(g, Occupancy::Unknown);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const std::size_t k = g.offset({ix, iy});
      if (!seen[k]) {
        continue;
      }
      if (log_odds[k] > occ_lo) {
        map.set(ix, iy, Occupancy::Occupied);
      } else if (log_odds[k] < free_lo) {
        map.set(ix, iy, Occupancy::Free);
      }
    }
  }
  return map;
}

}  // namespace bioloc
