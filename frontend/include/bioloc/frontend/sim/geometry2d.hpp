#pragma once

#include <optional>
#include <vector>

namespace bioloc::sim {

/// @brief A point or vector in the plane, metres.
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

/// @brief Distance along the ray origin + t·direction (t ≥ 0) to segment [a, b], or nullopt
/// if the ray misses it.
///
/// `direction` must be a unit vector, so t is in metres. A ray that runs along a collinear
/// segment hits it where it first touches it.
std::optional<double> raySegmentDistance(const Point2& origin, const Point2& direction,
                                         const Point2& a, const Point2& b);

/// @brief Euclidean distance from p to the closed segment [a, b].
double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b);

/// @brief Whether p lies inside a simple polygon (even-odd rule; points on the border may go
/// either way).
bool pointInPolygon(const Point2& p, const std::vector<Point2>& polygon);

/// @brief Whether p lies inside or on a convex polygon whose vertices run counter-clockwise.
bool pointInConvexPolygon(const Point2& p, const std::vector<Point2>& polygon);

/// @brief Whether a convex counter-clockwise polygon and the axis-aligned box
/// [x0, x1] × [y0, y1] share interior area (separating-axis test; touching edges do not count).
bool convexPolygonOverlapsBox(const std::vector<Point2>& polygon, double x0, double y0, double x1,
                              double y1);

/// @brief Signed area of a polygon: positive when its vertices run counter-clockwise.
double signedArea(const std::vector<Point2>& polygon);

}  // namespace bioloc::sim
