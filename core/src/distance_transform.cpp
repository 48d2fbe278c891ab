#include "bioloc/core/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "bioloc/core/detail/default_init_allocator.hpp"
#include "bioloc/core/detail/parallel_loops.hpp"

namespace bioloc {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Column distance of a cell whose column holds no Occupied cell: far above any map's
/// height (kMaxMapCells is 2^27), so that adding one never wraps.
constexpr std::uint32_t kNoObstacle = std::uint32_t{1} << 30;

/// Columns swept together in the column pass: wide enough for vector lanes and whole cache
/// lines, narrow enough that the map splits into many strips for the threads.
constexpr std::size_t kStripColumns = 256;
/// Rows per task of the row pass (each row costs a few microseconds).
constexpr std::size_t kRowGrain = 8;

using ColumnDistances = std::vector<std::uint32_t, detail::DefaultInitAllocator<std::uint32_t>>;

/// Scratch space of the 1D transform, allocated once per task rather than once per line.
struct Envelope {
  explicit Envelope(std::size_t n) : sites(n), bounds(n + 1), input(n), output(n) {}
  std::vector<int> sites;      ///< positions of the parabolas forming the lower envelope
  std::vector<double> bounds;  ///< envelope piece k covers [bounds[k], bounds[k + 1])
  std::vector<double> input;   ///< f of the line
  std::vector<double> output;  ///< the transformed line
};

/// 1D squared distance transform: out[q] = min_p (q - p)^2 + f[p] for q, p in [0, n).
///
/// Sites with f = +inf never lower the envelope, and leaving them out keeps the intersection
/// formula free of inf - inf. Inputs are integers (sums of squares), exact in doubles.
void transformLine(const double* f, double* out, std::size_t n, Envelope& e) {
  int k = -1;
  for (std::size_t qi = 0; qi < n; ++qi) {
    if (f[qi] == kInfinity) {
      continue;
    }
    const int q = static_cast<int>(qi);
    const double fq = f[qi] + static_cast<double>(q) * q;
    double s = -kInfinity;
    while (k >= 0) {
      const int v = e.sites[static_cast<std::size_t>(k)];
      const double fv = f[static_cast<std::size_t>(v)] + static_cast<double>(v) * v;
      s = (fq - fv) / (2.0 * (q - v));
      if (s > e.bounds[static_cast<std::size_t>(k)]) {
        break;
      }
      --k;  // parabola v lies above the new one everywhere it was the lowest
    }
    if (k < 0) {
      s = -kInfinity;
    }
    ++k;
    e.sites[static_cast<std::size_t>(k)] = q;
    e.bounds[static_cast<std::size_t>(k)] = s;
    e.bounds[static_cast<std::size_t>(k) + 1] = kInfinity;
  }
  if (k < 0) {
    std::fill(out, out + n, kInfinity);
    return;
  }
  std::size_t piece = 0;
  for (std::size_t qi = 0; qi < n; ++qi) {
    const auto q = static_cast<double>(qi);
    while (e.bounds[piece + 1] < q) {
      ++piece;
    }
    const int v = e.sites[piece];
    const double d = q - v;
    out[qi] = d * d + f[static_cast<std::size_t>(v)];
  }
}

/// Column pass: per cell, the distance in cells to the nearest Occupied cell of its column
/// (kNoObstacle or more when the column has none). On binary input the column transform is
/// exactly this distance, squared; two sweeps (up, then down) find it a row at a time, so
/// the map is read and written in rows (branch-free, vectorized), a strip of columns per
/// task.
ColumnDistances columnDistances(const OccupancyGrid& map) {
  const GridGeometry& g = map.geometry();
  const auto width = static_cast<std::size_t>(g.width);
  const auto height = static_cast<std::size_t>(g.height);
  const Occupancy* cells = map.cells().cells.data();
  ColumnDistances distance(g.size());  // every cell written below
  const std::size_t strips = (width + kStripColumns - 1) / kStripColumns;
  parallelFor(strips, 1, [&](std::size_t begin, std::size_t end) {
    const std::size_t x0 = begin * kStripColumns;
    const std::size_t x1 = std::min(width, end * kStripColumns);
    // Upward: distance to the nearest obstacle at or below, saturating at kNoObstacle.
    for (std::size_t ix = x0; ix < x1; ++ix) {
      distance[ix] = cells[ix] == Occupancy::Occupied ? 0 : kNoObstacle;
    }
    for (std::size_t iy = 1; iy < height; ++iy) {
      const Occupancy* row = cells + iy * width;
      std::uint32_t* out = distance.data() + iy * width;
      const std::uint32_t* below = out - width;
      for (std::size_t ix = x0; ix < x1; ++ix) {
        const std::uint32_t up = std::min(below[ix] + 1, kNoObstacle);
        out[ix] = row[ix] == Occupancy::Occupied ? 0 : up;
      }
    }
    // Downward: the nearer of that and the nearest obstacle above.
    for (std::size_t iy = height - 1; iy-- > 0;) {
      std::uint32_t* out = distance.data() + iy * width;
      const std::uint32_t* above = out + width;
      for (std::size_t ix = x0; ix < x1; ++ix) {
        out[ix] = std::min(out[ix], std::min(above[ix] + 1, kNoObstacle));
      }
    }
  });
  return distance;
}

}  // namespace

void forEachSquaredDistanceRow(const OccupancyGrid& map, double site_limit,
                               const SquaredDistanceRowSink& sink) {
  const GridGeometry& g = map.geometry();
  if (g.size() == 0) {
    return;
  }
  const auto width = static_cast<std::size_t>(g.width);
  const auto height = static_cast<std::size_t>(g.height);
  const ColumnDistances columns = columnDistances(map);
  parallelFor(height, kRowGrain, [&](std::size_t begin, std::size_t end) {
    Envelope envelope(width);
    for (std::size_t iy = begin; iy != end; ++iy) {
      const std::uint32_t* column = columns.data() + iy * width;
      for (std::size_t ix = 0; ix < width; ++ix) {
        const double d = column[ix] >= kNoObstacle ? kInfinity : static_cast<double>(column[ix]);
        const double squared = d * d;
        envelope.input[ix] = squared < site_limit ? squared : kInfinity;
      }
      transformLine(envelope.input.data(), envelope.output.data(), width, envelope);
      sink(iy, envelope.output.data());
    }
  });
}

Grid2D<float> distanceToOccupied(const OccupancyGrid& map) {
  const GridGeometry& g = map.geometry();
  Grid2D<float> result(g, std::numeric_limits<float>::infinity());
  const auto width = static_cast<std::size_t>(g.width);
  forEachSquaredDistanceRow(map, kInfinity, [&](std::size_t iy, const double* squared) {
    float* out = result.cells.data() + iy * width;
    for (std::size_t ix = 0; ix < width; ++ix) {
      out[ix] = static_cast<float>(std::sqrt(squared[ix]) * g.resolution);
    }
  });
  return result;
}

}  // namespace bioloc
