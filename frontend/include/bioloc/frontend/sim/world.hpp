#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bioloc/frontend/sim/geometry2d.hpp"

namespace bioloc::sim {

/// @brief An axis-aligned rectangle, metres.
struct Box2 {
  double x0 = 0.0;
  double y0 = 0.0;
  double x1 = 0.0;
  double y1 = 0.0;
};

/// @brief The first wall surface a ray meets.
struct RayHit {
  double range = 0.0;               ///< m to the surface, or max_range if none is closer
  std::optional<std::size_t> wall;  ///< index into World::walls(), none when nothing was hit
};

/// @brief A simulated environment as exact geometry: solid convex wall polygons inside an
/// interior outline.
///
/// The walls are what the simulated LiDAR sees (exact ray–segment intersection). The interior
/// is the region a map calls known: inside it, space that no wall covers is free; outside it
/// everything is unknown. Outer walls should straddle the interior's border.
class World {
 public:
  /// @brief An empty world called `name` whose known region is the simple polygon `interior`.
  World(std::string name, std::vector<Point2> interior);

  /// @brief Adds a solid convex polygon (either orientation; stored counter-clockwise).
  /// Throws ConfigError if it has fewer than 3 vertices, no area or is not convex.
  void addWall(std::vector<Point2> polygon);
  /// @brief Adds the solid axis-aligned box [x0, x1] × [y0, y1].
  void addBox(const Box2& box);
  /// @brief Adds a straight wall of the given thickness centred on [a, b], extended by half
  /// its thickness at both ends so that walls meeting at a point close the corner.
  void addThickSegment(const Point2& a, const Point2& b, double thickness);
  /// @brief Adds a wall like addWall() and marks it as a cue: an object that breaks the
  /// world's symmetry, whose sightings the simulator records (meta.json `cue_visible`).
  void addCue(std::vector<Point2> polygon);

  /// @brief The world's name (e.g. "maze").
  [[nodiscard]] const std::string& name() const { return name_; }
  /// @brief The outline of the known region.
  [[nodiscard]] const std::vector<Point2>& interior() const { return interior_; }
  /// @brief All wall polygons, counter-clockwise.
  [[nodiscard]] const std::vector<std::vector<Point2>>& walls() const { return walls_; }
  /// @brief Whether walls()[wall] was added by addCue().
  [[nodiscard]] bool isCue(std::size_t wall) const;
  /// @brief Whether the world has any cue.
  [[nodiscard]] bool hasCue() const { return !cue_walls_.empty(); }
  /// @brief Bounding box of the interior outline and all walls.
  [[nodiscard]] Box2 bounds() const;

  /// @brief Whether (x, y) lies inside the known region's outline.
  [[nodiscard]] bool isInterior(double x, double y) const;
  /// @brief Whether (x, y) lies inside (or on) a wall.
  [[nodiscard]] bool isInsideWall(double x, double y) const;
  /// @brief Whether (x, y) is inside the interior and not inside a wall.
  [[nodiscard]] bool isFree(double x, double y) const {
    return isInterior(x, y) && !isInsideWall(x, y);
  }
  /// @brief Exact distance from (x, y) along heading `angle` (radians) to the first wall
  /// surface, or max_range if there is none closer. 0 from inside a wall.
  [[nodiscard]] double castRay(double x, double y, double angle, double max_range) const {
    return castRayHit(x, y, angle, max_range).range;
  }
  /// @brief castRay() and the wall it stops at (none when it reaches max_range, or when
  /// (x, y) is inside a wall).
  [[nodiscard]] RayHit castRayHit(double x, double y, double angle, double max_range) const;
  /// @brief Distance from (x, y) to the nearest wall surface; 0 inside a wall.
  [[nodiscard]] double clearance(double x, double y) const;

 private:
  std::string name_;
  std::vector<Point2> interior_;
  std::vector<std::vector<Point2>> walls_;
  std::vector<Box2> wall_bounds_;  // per wall, to skip most walls per ray cheaply
  std::vector<std::size_t> cue_walls_;
};

}  // namespace bioloc::sim
