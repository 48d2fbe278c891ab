#include "bioloc/maps/octomap_lidar_simulator.hpp"

#include <cmath>
#include <optional>

#include "bioloc/core/detail/parallel_loops.hpp"
#include "bioloc/core/error.hpp"
#include "octomap_tree_dispatch.hpp"

namespace bioloc {
namespace {

void checkModel(const SpinningLidarModel& m) {
  const double half_pi = std::numbers::pi / 2;
  if (m.rings < 1) throw ConfigError("the LiDAR needs at least one ring");
  if (!(m.elevation_min >= -half_pi && m.elevation_max <= half_pi &&
        m.elevation_min <= m.elevation_max)) {
    throw ConfigError(
        "LiDAR elevations must satisfy -pi/2 <= elevation_min <= elevation_max <= pi/2");
  }
  if (!(m.azimuth_step > 0.0 && m.azimuth_step <= 2 * std::numbers::pi)) {
    throw ConfigError("the LiDAR azimuth step must lie in (0, 2 pi] rad");
  }
  if (!(m.range_min >= 0.0 && m.range_max > m.range_min && std::isfinite(m.range_max))) {
    throw ConfigError("LiDAR ranges must satisfy 0 <= range_min < range_max < inf");
  }
  if (!(m.range_noise >= 0.0 && std::isfinite(m.range_noise))) {
    throw ConfigError("the LiDAR range noise must be a finite standard deviation >= 0");
  }
}

// SplitMix64: a counter-based generator, so each firing's noise depends on its indices only.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double unitUniform(std::uint64_t bits) {  // in (0, 1): never 0, so log() is finite
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
}

double gaussian(std::uint64_t seed, std::uint64_t firing) {
  const std::uint64_t a = mix(seed ^ mix(2 * firing));
  const std::uint64_t b = mix(seed ^ mix(2 * firing + 1));
  return std::sqrt(-2.0 * std::log(unitUniform(a))) *
         std::cos(2.0 * std::numbers::pi * unitUniform(b));
}

// Range along a unit direction to where the beam enters the first occupied voxel, if any.
template <typename Tree>
std::optional<double> castBeam(const Tree& tree, const octomap::point3d& origin,
                               const octomap::point3d& direction, double max_range) {
  octomap::point3d centre;
  if (!tree.castRay(origin, direction, centre, /*ignoreUnknownCells=*/true, max_range)) {
    return std::nullopt;
  }
  octomap::point3d face;
  if (tree.getRayIntersection(origin, direction, centre, face)) {
    return static_cast<double>((face - origin).norm());
  }
  // Degenerate geometry (e.g. the origin inside the hit voxel): the centre's depth.
  return static_cast<double>((centre - origin).dot(direction));
}

template <typename Tree>
std::vector<Eigen::Vector3f> simulate(const Tree& tree, const Eigen::Isometry3d& pose,
                                      const SpinningLidarModel& m, std::uint64_t seed) {
  const auto columns = static_cast<int>(std::ceil(2 * std::numbers::pi / m.azimuth_step - 1e-9));
  const int rings = m.rings;
  const double elevation_step = rings > 1 ? (m.elevation_max - m.elevation_min) / (rings - 1) : 0.0;
  // castRay stops at the centre of the hit voxel, up to half a diagonal past its face.
  const double cast_range = m.range_max + tree.getResolution() * 2.0;
  const Eigen::Vector3d t = pose.translation();
  const Eigen::Matrix3d rotation = pose.rotation();
  const octomap::point3d origin(static_cast<float>(t.x()), static_cast<float>(t.y()),
                                static_cast<float>(t.z()));

  std::vector<float> ranges(static_cast<std::size_t>(columns) * rings, -1.0f);  // < 0: none
  parallelFor(static_cast<std::size_t>(columns), 1, [&](std::size_t begin, std::size_t end) {
    for (int k = static_cast<int>(begin); k != static_cast<int>(end); ++k) {
      const double azimuth = k * m.azimuth_step;
      for (int ring = 0; ring < rings; ++ring) {
        const double elevation = m.elevation_min + ring * elevation_step;
        const Eigen::Vector3d local(std::cos(elevation) * std::cos(azimuth),
                                    std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
        const Eigen::Vector3d world = rotation * local;
        const octomap::point3d direction(static_cast<float>(world.x()),
                                         static_cast<float>(world.y()),
                                         static_cast<float>(world.z()));
        std::optional<double> range = castBeam(tree, origin, direction, cast_range);
        if (!range) continue;
        const std::size_t slot = static_cast<std::size_t>(k) * rings + ring;
        if (m.range_noise > 0.0) *range += m.range_noise * gaussian(seed, slot);
        if (*range >= m.range_min && *range < m.range_max) {
          ranges[slot] = static_cast<float>(*range);
        }
      }
    }
  });

  std::vector<Eigen::Vector3f> points;
  for (int k = 0; k < columns; ++k) {
    const double azimuth = k * m.azimuth_step;
    for (int ring = 0; ring < rings; ++ring) {
      const float range = ranges[static_cast<std::size_t>(k) * rings + ring];
      if (range < 0.0f) continue;
      const double elevation = m.elevation_min + ring * elevation_step;
      const Eigen::Vector3d local(std::cos(elevation) * std::cos(azimuth),
                                  std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
      points.push_back((local * static_cast<double>(range)).cast<float>());
    }
  }
  return points;
}

}  // namespace

std::vector<Eigen::Vector3f> simulateSpinningLidar(const octomap::AbstractOccupancyOcTree& tree,
                                                   const Eigen::Isometry3d& sensor_pose,
                                                   const SpinningLidarModel& model,
                                                   std::uint64_t seed) {
  checkModel(model);
  return detail::visitOccupancyTree(
      tree, [&](const auto& t) { return simulate(t, sensor_pose, model, seed); });
}

}  // namespace bioloc
