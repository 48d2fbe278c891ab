#include "bioloc/frontend/landmarks/corner_detection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

// Arms closer to parallel than this (sine of the angle between them) do not define a
// point well enough to move a corner to their intersection.
constexpr double kMinArmSine = 0.2;

bool finiteAtLeast(double value, double low) { return std::isfinite(value) && value >= low; }

// Index i + offset on a ring of n points.
std::size_t wrapIndex(std::size_t i, std::ptrdiff_t offset, std::size_t n) {
  const auto signed_n = static_cast<std::ptrdiff_t>(n);
  std::ptrdiff_t j = (static_cast<std::ptrdiff_t>(i) + offset) % signed_n;
  if (j < 0) j += signed_n;
  return static_cast<std::size_t>(j);
}

// Running sums of a set of points, giving its mean and 2×2 covariance.
struct Moments {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;

  void add(const Eigen::Vector2f& p) {
    const double x = p.x();
    const double y = p.y();
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
  }
  [[nodiscard]] Eigen::Vector2d mean() const { return {sx / n, sy / n}; }
  [[nodiscard]] double cxx() const { return sxx / n - (sx / n) * (sx / n); }
  [[nodiscard]] double cxy() const { return sxy / n - (sx / n) * (sy / n); }
  [[nodiscard]] double cyy() const { return syy / n - (sy / n) * (sy / n); }
};

// Moments about a local origin: sums of squares of metre-scale offsets keep their precision
// where sums of squares of map coordinates 80 m away would not.
Moments momentsAround(const std::vector<Eigen::Vector2f>& points, std::size_t centre,
                      std::ptrdiff_t first, std::ptrdiff_t last) {
  Moments m;
  const std::size_t n = points.size();
  for (std::ptrdiff_t j = first; j <= last; ++j) {
    m.add(points[wrapIndex(centre, j, n)] - points[centre]);
  }
  return m;
}

// λ_min of the 2×2 covariance: the variance across the principal line, 0 when degenerate.
double smallestEigenvalue(const Moments& m) {
  const double a = m.cxx();
  const double b = m.cxy();
  const double c = m.cyy();
  const double largest = 0.5 * (a + c) + std::hypot(0.5 * (a - c), b);
  if (!(largest > 0.0)) return 0.0;
  // det / λ_max rather than trace/2 - half_gap, which cancels catastrophically on a wall.
  return std::max(0.0, (a * c - b * b) / largest);
}

// λ_min / (λ_min + λ_max) of the 2×2 covariance, 0 for a degenerate (single-point) window.
double surfaceVariation(const Moments& m) {
  const double trace = m.cxx() + m.cyy();
  if (!(trace > 0.0)) return 0.0;
  return smallestEigenvalue(m) / trace;
}

// Unit direction of the principal axis of the covariance.
Eigen::Vector2d principalDirection(const Moments& m) {
  const double a = m.cxx();
  const double b = m.cxy();
  const double c = m.cyy();
  const double angle = 0.5 * std::atan2(2.0 * b, a - c);
  return {std::cos(angle), std::sin(angle)};
}

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

// The window's sample farthest from the chord between its ends: the vertex of a two-arm
// polyline wherever it sits in the window, even when one arm is sampled far more sparsely
// (a wall seen at a grazing angle), which shifts the curvature peak along the other arm.
std::size_t vertexOfWindow(const std::vector<Eigen::Vector2f>& points, std::size_t centre,
                           std::ptrdiff_t k) {
  const std::size_t n = points.size();
  const Eigen::Vector2d a = points[wrapIndex(centre, -k, n)].cast<double>();
  const Eigen::Vector2d b = points[wrapIndex(centre, k, n)].cast<double>();
  const Eigen::Vector2d chord = b - a;
  const double length = chord.norm();
  std::size_t best = centre;
  double best_distance = -1.0;
  for (std::ptrdiff_t j = -k; j <= k; ++j) {
    const std::size_t index = wrapIndex(centre, j, n);
    const Eigen::Vector2d d = points[index].cast<double>() - a;
    const double distance = length > 0.0 ? std::abs(cross(chord, d)) / length : d.norm();
    if (distance > best_distance) {
      best_distance = distance;
      best = index;
    }
  }
  return best;
}

// How many samples from v in direction `step` (+1 or -1), up to k, lie on v's surface.
std::ptrdiff_t armLength(const std::vector<std::uint8_t>& cut, std::size_t v, std::ptrdiff_t step,
                         std::ptrdiff_t k) {
  const std::size_t n = cut.size();
  std::ptrdiff_t length = 0;
  while (length < k) {
    // Stepping back from v - length crosses link v - length - 1, forward link v + length.
    const std::size_t link = wrapIndex(v, step < 0 ? -length - 1 : length, n);
    if (cut[link] != 0) break;
    ++length;
  }
  return length;
}

// The corner at sample v moved to where the lines of its two arms meet, if they do so
// unambiguously nearby; else the sample itself.
Eigen::Vector2f refineAtArmIntersection(const std::vector<Eigen::Vector2f>& points, std::size_t v,
                                        std::ptrdiff_t before_length, std::ptrdiff_t after_length,
                                        double max_residual) {
  const std::size_t n = points.size();
  if (before_length < 2 || after_length < 2) return points[v];
  const Moments before = momentsAround(points, v, -before_length, -1);
  const Moments after = momentsAround(points, v, 1, after_length);
  const double max_variance = max_residual * max_residual;
  if (smallestEigenvalue(before) > max_variance || smallestEigenvalue(after) > max_variance) {
    return points[v];
  }
  const Eigen::Vector2d d1 = principalDirection(before);
  const Eigen::Vector2d d2 = principalDirection(after);
  const double sine = cross(d1, d2);
  if (std::abs(sine) < kMinArmSine) return points[v];
  // Solve c1 + s d1 = c2 + t d2 for s (offsets relative to sample v).
  const Eigen::Vector2d c1 = before.mean();
  const Eigen::Vector2d c2 = after.mean();
  const double s = cross(c2 - c1, d2) / sine;
  const Eigen::Vector2d offset = c1 + s * d1;
  const double reach = std::max((points[wrapIndex(v, -1, n)] - points[v]).norm(),
                                (points[wrapIndex(v, 1, n)] - points[v]).norm());
  if (!(offset.norm() <= reach)) return points[v];
  return points[v] + offset.cast<float>();
}

// A curvature peak and the vertex sample it points at.
struct Candidate {
  std::size_t vertex;
  std::size_t peak;
  double curvature;
};

// Whether candidate a beats candidate b (ties: the earlier peak).
bool stronger(const Candidate& a, const Candidate& b) {
  return a.curvature != b.curvature ? a.curvature > b.curvature : a.peak < b.peak;
}

}  // namespace

void validateCornerExtraction(const ViewCellParams& params) {
  const auto fail = [](const std::string& what) { throw ConfigError("view cells: " + what); };
  if (!(finiteAtLeast(params.voxel_size, 0.0) && params.voxel_size > 0.0)) {
    fail("voxel_size must be a positive number of metres");
  }
  if (params.curvature_neighbours < 1) fail("curvature_neighbours must be at least 1");
  if (!(finiteAtLeast(params.corner_curvature_min, 0.0) && params.corner_curvature_min <= 0.5)) {
    fail("corner_curvature_min must lie in [0, 0.5]");
  }
  if (!finiteAtLeast(params.corner_suppression_radius, 0.0)) {
    fail("corner_suppression_radius must be a non-negative number of metres");
  }
  if (params.max_corners < 1) fail("max_corners must be at least 1");
  if (!finiteAtLeast(params.break_distance, 0.0)) {
    fail("break_distance must be a non-negative number of metres");
  }
  if (!finiteAtLeast(params.break_range_fraction, 0.0)) {
    fail("break_range_fraction must be a non-negative number");
  }
  if (!finiteAtLeast(params.refine_max_arm_residual, 0.0)) {
    fail("refine_max_arm_residual must be a non-negative number of metres");
  }
}

std::vector<Corner> detectCornersAlongScan(const std::vector<Eigen::Vector2f>& ordered_points,
                                           const Eigen::Vector2f& sensor_origin, bool closed,
                                           const ViewCellParams& params) {
  validateCornerExtraction(params);
  const std::vector<Eigen::Vector2f>& p = ordered_points;
  const std::size_t n = p.size();
  const std::size_t k = params.curvature_neighbours;
  if (n < 2 * k + 1) return {};

  // cut[i]: the link from point i to point i + 1 (mod n) crosses a gap.
  std::vector<std::uint8_t> cut(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    const double range = std::min((p[i] - sensor_origin).norm(), (p[next] - sensor_origin).norm());
    const double limit = params.break_distance + params.break_range_fraction * range;
    cut[i] = (p[next] - p[i]).norm() > limit ? 1 : 0;
  }
  if (!closed) cut[n - 1] = 1;

  // curvature[i] < 0: no window around i. Links i-k .. i+k-1 must all hold, counted by a
  // running sum over a window of 2k links.
  const auto sk = static_cast<std::ptrdiff_t>(k);
  std::vector<double> curvature(n, -1.0);
  std::size_t cuts_in_window = 0;
  for (std::ptrdiff_t j = -sk; j < sk; ++j) cuts_in_window += cut[wrapIndex(0, j, n)];
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      cuts_in_window -= cut[wrapIndex(i, -sk - 1, n)];
      cuts_in_window += cut[wrapIndex(i, sk - 1, n)];
    }
    if (cuts_in_window == 0) curvature[i] = surfaceVariation(momentsAround(p, i, -sk, sk));
  }

  // A candidate is a peak along the scan whose both neighbours have windows too: where the
  // curvature still rises towards a surface's end, the peak lies beyond what can be seen.
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < n; ++i) {
    const double before = curvature[wrapIndex(i, -1, n)];
    const double after = curvature[wrapIndex(i, 1, n)];
    if (curvature[i] >= params.corner_curvature_min && before >= 0.0 && after >= 0.0 &&
        curvature[i] >= before && curvature[i] >= after) {
      candidates.push_back({vertexOfWindow(p, i, sk), i, curvature[i]});
    }
  }

  // Occluding edges: the nearer point at a cut, with a straight run of k samples behind it.
  if (params.occluding_edges) {
    const double max_variance = params.refine_max_arm_residual * params.refine_max_arm_residual;
    for (std::size_t i = 0; i < n; ++i) {
      if (cut[i] == 0 || (!closed && i == n - 1)) continue;
      const std::size_t next = (i + 1) % n;
      const bool this_nearer = (p[i] - sensor_origin).norm() < (p[next] - sensor_origin).norm();
      const std::size_t edge = this_nearer ? i : next;
      const std::ptrdiff_t step = this_nearer ? -1 : 1;
      if (armLength(cut, edge, step, sk) < sk) continue;
      const Moments arm = step < 0 ? momentsAround(p, edge, -sk, 0) : momentsAround(p, edge, 0, sk);
      if (smallestEigenvalue(arm) > max_variance) continue;
      // A jump that continues the arm's line is the same wall seen at a grazing angle (its
      // samples spread out), not an occlusion: the surface goes on, so no end is seen.
      const std::size_t far = this_nearer ? next : i;
      const Eigen::Vector2d link = (p[far] - p[edge]).cast<double>().normalized();
      if (std::abs(cross(principalDirection(arm), link)) < kMinArmSine) continue;
      candidates.push_back({edge, edge, params.corner_curvature_min});
    }
  }

  // Non-maximum suppression among candidates (a weaker point cannot beat a candidate); two
  // peaks pointing at one vertex are one corner.
  const double radius_sq = params.corner_suppression_radius * params.corner_suppression_radius;
  std::vector<Candidate> kept;
  for (const Candidate& c : candidates) {
    const bool dominated =
        std::any_of(candidates.begin(), candidates.end(), [&](const Candidate& o) {
          const bool near =
              o.vertex == c.vertex || (p[o.vertex] - p[c.vertex]).squaredNorm() < radius_sq;
          return o.peak != c.peak && near && stronger(o, c);
        });
    if (!dominated) kept.push_back(c);
  }
  if (kept.size() > params.max_corners) {
    std::sort(kept.begin(), kept.end(), stronger);
    kept.resize(params.max_corners);
  }
  std::sort(kept.begin(), kept.end(),
            [](const Candidate& a, const Candidate& b) { return a.vertex < b.vertex; });

  std::vector<Corner> corners;
  corners.reserve(kept.size());
  for (const Candidate& c : kept) {
    Eigen::Vector2f position = p[c.vertex];
    if (params.refine_at_arm_intersection) {
      position =
          refineAtArmIntersection(p, c.vertex, armLength(cut, c.vertex, -1, sk),
                                  armLength(cut, c.vertex, 1, sk), params.refine_max_arm_residual);
    }
    corners.push_back({position, static_cast<float>(c.curvature), c.vertex});
  }
  return corners;
}

}  // namespace bioloc
