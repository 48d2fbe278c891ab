#include "bioloc/core/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace bioloc {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Columns handled together in the column pass: the map is read and written a row of a tile
/// at a time (cache lines, not single bytes), while each column is transformed contiguously.
constexpr std::size_t kTileColumns = 16;

/// Scratch space of the 1D transform, allocated once per map rather than once per line.
struct Envelope {
  explicit Envelope(std::size_t n) : sites(n), bounds(n + 1) {}
  std::vector<int> sites;      ///< positions of the parabolas forming the lower envelope
  std::vector<double> bounds;  ///< envelope piece k covers [bounds[k], bounds[k + 1])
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

}  // namespace

Grid2D<float> distanceToOccupied(const OccupancyGrid& map) {
  const GridGeometry& g = map.geometry();
  Grid2D<float> result(g, std::numeric_limits<float>::infinity());
  if (g.size() == 0) {
    return result;
  }
  const auto width = static_cast<std::size_t>(g.width);
  const auto height = static_cast<std::size_t>(g.height);
  const Occupancy* cells = map.cells().cells.data();
  Envelope envelope(std::max(width, height));

  // Column pass: squared distances in cells, row-major; doubles keep them exact.
  std::vector<double> columns(g.size());
  std::vector<double> tile_in(kTileColumns * height);
  std::vector<double> tile_out(kTileColumns * height);
  for (std::size_t x0 = 0; x0 < width; x0 += kTileColumns) {
    const std::size_t tile = std::min(kTileColumns, width - x0);
    for (std::size_t iy = 0; iy < height; ++iy) {
      const Occupancy* row = cells + iy * width + x0;
      for (std::size_t b = 0; b < tile; ++b) {
        tile_in[b * height + iy] = row[b] == Occupancy::Occupied ? 0.0 : kInfinity;
      }
    }
    for (std::size_t b = 0; b < tile; ++b) {
      transformLine(tile_in.data() + b * height, tile_out.data() + b * height, height, envelope);
    }
    for (std::size_t iy = 0; iy < height; ++iy) {
      double* row = columns.data() + iy * width + x0;
      for (std::size_t b = 0; b < tile; ++b) {
        row[b] = tile_out[b * height + iy];
      }
    }
  }

  // Row pass over the column distances, then metres.
  std::vector<double> line(width);
  for (std::size_t iy = 0; iy < height; ++iy) {
    transformLine(columns.data() + iy * width, line.data(), width, envelope);
    float* out = result.cells.data() + iy * width;
    for (std::size_t ix = 0; ix < width; ++ix) {
      out[ix] = static_cast<float>(std::sqrt(line[ix]) * g.resolution);
    }
  }
  return result;
}

}  // namespace bioloc
