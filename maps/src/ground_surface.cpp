#include "bioloc/maps/ground_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Offset {
  int dx, dy;
  double distance;  // in cells
};

// The eight neighbours; the first four are the 4-neighbours.
constexpr Offset kNeighbours[8] = {{1, 0, 1.0},
                                   {-1, 0, 1.0},
                                   {0, 1, 1.0},
                                   {0, -1, 1.0},
                                   {1, 1, std::numbers::sqrt2},
                                   {-1, 1, std::numbers::sqrt2},
                                   {1, -1, std::numbers::sqrt2},
                                   {-1, -1, std::numbers::sqrt2}};

class Cells {
 public:
  explicit Cells(const GridGeometry& g) : w_(g.width), h_(g.height) {}
  [[nodiscard]] bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < w_ && y < h_; }
  [[nodiscard]] std::size_t at(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(x);
  }
  [[nodiscard]] int width() const { return w_; }
  [[nodiscard]] int height() const { return h_; }

 private:
  int w_, h_;
};

// min over q of (z(q) + slope * chamfer distance(c, q)): two raster passes with the 3x3
// chamfer mask (1, sqrt 2) in cells, which is exact for that metric and never below the
// Euclidean distance, so it errs towards keeping cells as ground.
std::vector<double> slopeEnvelope(const std::vector<float>& z, const std::vector<float>* bound,
                                  const Cells& cells, double slope_per_cell) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> env(z.size(), kInf);
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (!std::isnan(z[i])) env[i] = z[i];
    if (bound != nullptr && !std::isnan((*bound)[i]))
      env[i] = std::min(env[i], double{(*bound)[i]});
  }
  const double axial = slope_per_cell, diagonal = slope_per_cell * std::numbers::sqrt2;
  auto relax = [&](int x, int y, int dx, int dy, double cost) {
    const int nx = x + dx, ny = y + dy;
    if (!cells.inside(nx, ny)) return;
    double& e = env[cells.at(x, y)];
    e = std::min(e, env[cells.at(nx, ny)] + cost);
  };
  for (int y = 0; y < cells.height(); ++y) {
    for (int x = 0; x < cells.width(); ++x) {
      relax(x, y, -1, 0, axial);
      relax(x, y, 0, -1, axial);
      relax(x, y, -1, -1, diagonal);
      relax(x, y, 1, -1, diagonal);
    }
  }
  for (int y = cells.height() - 1; y >= 0; --y) {
    for (int x = cells.width() - 1; x >= 0; --x) {
      relax(x, y, 1, 0, axial);
      relax(x, y, 0, 1, axial);
      relax(x, y, 1, 1, diagonal);
      relax(x, y, -1, 1, diagonal);
    }
  }
  return env;
}

// Steps 1 and 2: the cells of the lowest surface that are ground; NaN elsewhere.
std::vector<float> groundCells(const std::vector<float>& z, const std::vector<float>* bound,
                               const Cells& cells, double slope_per_cell, double tolerance,
                               double step_limit, std::size_t* rejected) {
  const std::vector<double> env = slopeEnvelope(z, bound, cells, slope_per_cell);
  std::vector<float> ground(z.size(), kNaN);
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (!std::isnan(z[i]) && z[i] <= env[i] + tolerance) {
      ground[i] = z[i];
      queue.push_back(i);
    }
  }
  // Breadth first, in index order: the result does not depend on the order anyway, since a
  // cell is ground again iff a chain of close-enough neighbours links it to ground.
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t i = queue[head];
    const int x = static_cast<int>(i % static_cast<std::size_t>(cells.width()));
    const int y = static_cast<int>(i / static_cast<std::size_t>(cells.width()));
    for (int k = 0; k < 4; ++k) {
      const int nx = x + kNeighbours[k].dx, ny = y + kNeighbours[k].dy;
      if (!cells.inside(nx, ny)) continue;
      const std::size_t n = cells.at(nx, ny);
      if (std::isnan(z[n]) || !std::isnan(ground[n])) continue;
      if (std::abs(static_cast<double>(z[n]) - z[i]) <= step_limit) {
        ground[n] = z[n];
        queue.push_back(n);
      }
    }
  }
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    dropped += !std::isnan(z[i]) && std::isnan(ground[i]) ? 1 : 0;
  }
  *rejected = dropped;
  return ground;
}

// Step 4: ring by ring, each ring computed from the cells known before it (so the result
// does not depend on the scan order).
std::size_t fillHoles(std::vector<float>& ground, const Cells& cells, int rings) {
  std::size_t filled = 0;
  std::vector<std::size_t> ring;
  std::vector<float> values;
  for (int r = 0; r < rings; ++r) {
    ring.clear();
    values.clear();
    for (int y = 0; y < cells.height(); ++y) {
      for (int x = 0; x < cells.width(); ++x) {
        if (!std::isnan(ground[cells.at(x, y)])) continue;
        double sum = 0.0;
        int known = 0;
        for (const Offset& o : kNeighbours) {
          const int nx = x + o.dx, ny = y + o.dy;
          if (!cells.inside(nx, ny)) continue;
          const float v = ground[cells.at(nx, ny)];
          if (std::isnan(v)) continue;
          sum += v;
          ++known;
        }
        if (known > 0) {
          ring.push_back(cells.at(x, y));
          values.push_back(static_cast<float>(sum / known));
        }
      }
    }
    if (ring.empty()) break;
    for (std::size_t k = 0; k < ring.size(); ++k) ground[ring[k]] = values[k];
    filled += ring.size();
  }
  return filled;
}

// Step 3: the median of the ground cells within `radius` cells of each cell: robust to the
// voxel noise of real floors, and it keeps the edge of a step where it is (each side has the
// majority on its own side). NaN where no ground cell is that close.
std::vector<float> medianOfGround(const std::vector<float>& ground, const Cells& cells,
                                  double radius) {
  const int r = static_cast<int>(std::floor(radius + 1e-9));
  std::vector<Offset> disk;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy <= radius * radius + 1e-9) disk.push_back({dx, dy, 0.0});
    }
  }
  std::vector<float> out(ground.size(), kNaN);
  std::vector<float> values;
  values.reserve(disk.size());
  for (int y = 0; y < cells.height(); ++y) {
    for (int x = 0; x < cells.width(); ++x) {
      values.clear();
      for (const Offset& o : disk) {
        const int nx = x + o.dx, ny = y + o.dy;
        if (!cells.inside(nx, ny)) continue;
        const float v = ground[cells.at(nx, ny)];
        if (!std::isnan(v)) values.push_back(v);
      }
      if (values.empty()) continue;
      // The lower median for an even count: a value that was measured, never a mean.
      const auto mid = values.begin() + static_cast<std::ptrdiff_t>((values.size() - 1) / 2);
      std::nth_element(values.begin(), mid, values.end());
      out[cells.at(x, y)] = *mid;
    }
  }
  return out;
}

// Step 5: the plane through the surface patch connected to (x, y) within `radius` cells
// whose neighbours differ by at most step_limit. Returns false for a patch too small or
// too thin to fit a plane.
class PatchPlane {
 public:
  PatchPlane(const Cells& cells, double radius_cells)
      : cells_(cells), radius2_(radius_cells * radius_cells), stamp_(0) {}

  bool fit(const std::vector<float>& g, int x, int y, double step_limit, double* height,
           double* gradient) {
    ++stamp_;
    if (seen_.size() != g.size()) seen_.assign(g.size(), 0);
    queue_.clear();
    queue_.push_back({x, y});
    seen_[cells_.at(x, y)] = stamp_;
    const double z0 = g[cells_.at(x, y)];
    // Sums of dx, dy, dz and their products, relative to the cell (better conditioned).
    double n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, syy = 0, sxy = 0, sxz = 0, syz = 0;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const auto [cx, cy] = queue_[head];
      const double dx = cx - x, dy = cy - y;
      const double dz = g[cells_.at(cx, cy)] - z0;
      n += 1;
      sx += dx;
      sy += dy;
      sz += dz;
      sxx += dx * dx;
      syy += dy * dy;
      sxy += dx * dy;
      sxz += dx * dz;
      syz += dy * dz;
      for (int k = 0; k < 4; ++k) {
        const int nx = cx + kNeighbours[k].dx, ny = cy + kNeighbours[k].dy;
        if (!cells_.inside(nx, ny)) continue;
        const double ddx = nx - x, ddy = ny - y;
        if (ddx * ddx + ddy * ddy > radius2_) continue;
        const std::size_t i = cells_.at(nx, ny);
        if (seen_[i] == stamp_ || std::isnan(g[i])) continue;
        if (std::abs(static_cast<double>(g[i]) - g[cells_.at(cx, cy)]) > step_limit) continue;
        seen_[i] = stamp_;
        queue_.push_back({nx, ny});
      }
    }
    // Centred normal equations of z = a + b dx + c dy.
    const double mx = sx / n, my = sy / n, mz = sz / n;
    const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
    const double cxz = sxz / n - mx * mz, cyz = syz / n - my * mz;
    const double det = cxx * cyy - cxy * cxy;
    if (n < 6 || det < 0.05) return false;  // a line of cells or fewer: no plane
    const double b = (cxz * cyy - cyz * cxy) / det;
    const double c = (cyz * cxx - cxz * cxy) / det;
    *height = z0 + mz - b * mx - c * my;
    *gradient = std::hypot(b, c);  // height per cell
    return true;
  }

 private:
  struct Cell {
    int x, y;
  };
  const Cells& cells_;
  double radius2_;
  unsigned stamp_;
  std::vector<unsigned> seen_;
  std::vector<Cell> queue_;
};

}  // namespace

void checkGroundSurfaceParams(const GroundSurfaceParams& p) {
  if (!(p.max_slope_deg > 0.0 && p.max_slope_deg < 90.0)) {
    throw ConfigError("the maximum ground slope must lie in (0, 90) degrees");
  }
  const auto metres = [](double v, const char* name) {
    if (!(v >= 0.0 && std::isfinite(v))) {
      throw ConfigError(std::string("the ground ") + name +
                        " must be a finite number of metres >= 0");
    }
  };
  metres(p.tolerance, "tolerance");
  metres(p.smoothing_radius, "smoothing radius");
  metres(p.fill_radius, "fill radius");
}

GroundSurface estimateGroundSurface(const Grid2D<float>& lowest, const GroundSurfaceParams& p,
                                    const Grid2D<float>* free_bottom) {
  checkGroundSurfaceParams(p);
  const GridGeometry& geo = lowest.geometry;
  if (!(geo.resolution > 0.0 && std::isfinite(geo.resolution))) {
    throw ConfigError("a ground surface needs a grid with a positive resolution");
  }
  const Cells cells(geo);
  const double res = geo.resolution;
  const double slope = std::tan(p.max_slope_deg * std::numbers::pi / 180.0);
  const double step_limit = p.tolerance + slope * res;  // between 4-neighbours

  GroundSurface out;
  out.height = Grid2D<float>(geo, kNaN);
  out.steep = Grid2D<std::uint8_t>(geo, 0);
  for (const float v : lowest.cells) out.measured += std::isnan(v) ? 0 : 1;
  if (free_bottom != nullptr && free_bottom->cells.size() != lowest.cells.size()) {
    throw ConfigError("the free-space bound of a ground surface must have the grid's size");
  }
  const std::vector<float>* bound = free_bottom != nullptr ? &free_bottom->cells : nullptr;
  const std::vector<float> samples =
      groundCells(lowest.cells, bound, cells, slope * res, p.tolerance, step_limit, &out.rejected);
  std::vector<float> ground = medianOfGround(samples, cells, p.smoothing_radius / res);
  // Steps and slopes are judged only where ground was seen within the smoothing radius: an
  // interpolated height says nothing about the shape of the ground.
  std::vector<std::uint8_t> supported(ground.size(), 0);
  for (std::size_t i = 0; i < ground.size(); ++i) supported[i] = std::isnan(ground[i]) ? 0 : 1;
  fillHoles(ground, cells, static_cast<int>(std::floor(p.fill_radius / res + 1e-9)));
  for (std::size_t i = 0; i < ground.size(); ++i) {
    out.filled += std::isnan(samples[i]) && !std::isnan(ground[i]) ? 1 : 0;
  }

  for (int y = 0; y < cells.height(); ++y) {
    for (int x = 0; x < cells.width(); ++x) {
      const float z = ground[cells.at(x, y)];
      if (supported[cells.at(x, y)] == 0) continue;
      for (const Offset& o : kNeighbours) {
        const int nx = x + o.dx, ny = y + o.dy;
        if (!cells.inside(nx, ny) || supported[cells.at(nx, ny)] == 0) continue;
        const float v = ground[cells.at(nx, ny)];
        if (z - v > p.tolerance + slope * res * o.distance) {
          out.steep.at(x, y) = 1;
          break;
        }
      }
    }
  }
  PatchPlane plane(cells, p.smoothing_radius / res);
  for (int y = 0; y < cells.height(); ++y) {
    for (int x = 0; x < cells.width(); ++x) {
      const float z = ground[cells.at(x, y)];
      if (std::isnan(z)) continue;
      double height = z, gradient = 0.0;
      if (supported[cells.at(x, y)] != 0 &&
          plane.fit(ground, x, y, step_limit, &height, &gradient) && gradient > slope * res) {
        out.steep.at(x, y) = 1;
      }
      out.height.at(x, y) = z;
    }
  }
  for (const std::uint8_t s : out.steep.cells) out.steep_cells += s;
  return out;
}

}  // namespace bioloc
