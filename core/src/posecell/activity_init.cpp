#include "bioloc/core/posecell/activity_init.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>

#include "bioloc/core/detail/parallel_loops.hpp"
#include "bioloc/core/posecell/detail/activity_ops.hpp"

namespace bioloc::posecell {

namespace {

// Network rows per task when finding the free cells.
constexpr std::size_t kFreeRowGrain = 64;

// Marks the pose cell holding each free map cell's centre. Centre sampling misses a free
// map cell that is smaller than a pose cell and not under its centre; this catches it.
void markPoseCellsOfFreeMapCells(const PoseCellGeometry& geometry,
                                 const Grid2D<std::uint8_t>& free_mask,
                                 std::vector<std::uint8_t>& free) {
  const GridGeometry& mg = free_mask.geometry;
  for (int my = 0; my < mg.height; ++my) {
    for (int mx = 0; mx < mg.width; ++mx) {
      if (free_mask.cells[mg.offset(CellIndex{mx, my})] == 0) continue;
      const Pose2D centre{mg.cellCenterX(mx), mg.cellCenterY(my), 0.0};
      const CellIndex3 c = geometry.cellOf(centre);
      if (geometry.containsXY(c.ix, c.iy)) {
        free[static_cast<std::size_t>(c.iy) * geometry.nx + c.ix] = 1;
      }
    }
  }
}

}  // namespace

std::vector<std::uint8_t> freeCells(const PoseCellGeometry& geometry,
                                    const Grid2D<std::uint8_t>& free_mask) {
  const auto nx = static_cast<std::size_t>(geometry.nx);
  const auto ny = static_cast<std::size_t>(geometry.ny);
  std::vector<std::uint8_t> free(nx * ny, 0);
  const GridGeometry& mg = free_mask.geometry;
  // worldToCell is separable: the mask column of each network column and the mask row of
  // each network row, once (-1 where the centre lies off the mask).
  std::vector<int> mask_column(nx);
  std::vector<int> mask_row(ny);
  for (std::size_t ix = 0; ix < nx; ++ix) {
    const int c = mg.worldToCell(geometry.centerX(static_cast<int>(ix)), 0.0).ix;
    mask_column[ix] = c >= 0 && c < mg.width ? c : -1;
  }
  for (std::size_t iy = 0; iy < ny; ++iy) {
    const int r = mg.worldToCell(0.0, geometry.centerY(static_cast<int>(iy))).iy;
    mask_row[iy] = r >= 0 && r < mg.height ? r : -1;
  }
  // Rows are independent, and the free count is an integer sum: the same for any split.
  const std::size_t any = parallelReduce(
      ny, kFreeRowGrain, std::size_t{0},
      [&](std::size_t begin, std::size_t end) {
        std::size_t found = 0;
        for (std::size_t iy = begin; iy != end; ++iy) {
          if (mask_row[iy] < 0) continue;
          const std::uint8_t* mask =
              free_mask.cells.data() +
              static_cast<std::size_t>(mask_row[iy]) * static_cast<std::size_t>(mg.width);
          std::uint8_t* out = free.data() + iy * nx;
          for (std::size_t ix = 0; ix < nx; ++ix) {
            const int c = mask_column[ix];
            out[ix] = c >= 0 && mask[c] != 0 ? 1 : 0;
            found += out[ix];
          }
        }
        return found;
      },
      [](std::size_t a, std::size_t b) { return a + b; });
  if (any == 0) markPoseCellsOfFreeMapCells(geometry, free_mask, free);
  return free;
}

void initializeGaussianActivity(BrickField& field, const Pose2D& mean, double sigma_xy,
                                double sigma_theta, std::size_t samples, std::uint64_t seed) {
  field.clear();
  const PoseCellGeometry& g = field.geometry();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const auto energy = static_cast<float>(1.0 / static_cast<double>(samples));
  for (std::size_t k = 0; k < samples; ++k) {
    const Pose2D p{mean.x + sigma_xy * unit(rng), mean.y + sigma_xy * unit(rng),
                   mean.theta + sigma_theta * unit(rng)};
    const CellIndex3 c = g.cellOf(p);
    field.addValue(c.ix, c.iy, c.itheta, energy);
  }
  normalizeActivity(field);
}

std::size_t initializeUniformActivity(BrickField& field, const std::vector<std::uint8_t>& free) {
  field.clear();
  const PoseCellGeometry& g = field.geometry();
  std::size_t free_xy = 0;
  std::vector<std::uint32_t> ids;
  std::vector<std::uint8_t> column(static_cast<std::size_t>(field.bricksX()) * field.bricksY(), 0);
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      if (free[static_cast<std::size_t>(iy) * g.nx + ix] == 0) continue;
      ++free_xy;
      column[static_cast<std::size_t>(iy >> kBrickShift) * field.bricksX() + (ix >> kBrickShift)] =
          1;
    }
  }
  if (free_xy == 0) return 0;
  for (int bt = 0; bt < field.bricksTheta(); ++bt) {
    for (int by = 0; by < field.bricksY(); ++by) {
      for (int bx = 0; bx < field.bricksX(); ++bx) {
        if (column[static_cast<std::size_t>(by) * field.bricksX() + bx] != 0) {
          ids.push_back(field.brickId(bx, by, bt));
        }
      }
    }
  }
  field.assignSorted(ids);  // ids are generated in ascending order
  const std::size_t count = free_xy * static_cast<std::size_t>(g.ntheta);
  const auto value = static_cast<float>(1.0 / static_cast<double>(count));
  for (std::size_t i = 0; i < field.size(); ++i) {
    const BrickCoord b = field.brickCoord(field.id(i));
    float* cells = field.data(i);
    for (int lt = 0; lt < kBrickEdge; ++lt) {
      const bool theta_in = b.btheta * kBrickEdge + lt < g.ntheta;
      for (int ly = 0; ly < kBrickEdge; ++ly) {
        const int iy = b.by * kBrickEdge + ly;
        for (int lx = 0; lx < kBrickEdge; ++lx) {
          const int ix = b.bx * kBrickEdge + lx;
          const bool on = theta_in && g.containsXY(ix, iy) &&
                          free[static_cast<std::size_t>(iy) * g.nx + ix] != 0;
          cells[brickLocal(lx, ly, lt)] = on ? value : 0.0f;
        }
      }
    }
    field.recomputeBox(i);
  }
  return count;
}

void seedActivity(BrickField& field, std::span<const CellIndex3> cells, float value) {
  struct Entry {
    CellIndex3 cell;
    float value;
  };
  std::vector<Entry> entries;
  entries.reserve(cells.size() + field.activeCellCount());
  field.forEachActive([&](int ix, int iy, int it, float v) {
    entries.push_back({{ix, iy, it}, v});
  });
  for (const CellIndex3& c : cells) entries.push_back({c, value});
  const auto brickOf = [&](const CellIndex3& c) {
    return field.brickId(c.ix >> kBrickShift, c.iy >> kBrickShift, c.itheta >> kBrickShift);
  };
  std::vector<std::uint32_t> ids;
  ids.reserve(entries.size());
  for (const Entry& e : entries) ids.push_back(brickOf(e.cell));
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  field.assignSorted(ids);
  for (std::size_t i = 0; i < field.size(); ++i) {
    std::fill(field.data(i), field.data(i) + kBrickCells, 0.0f);
  }
  for (const Entry& e : entries) {
    const auto i = static_cast<std::size_t>(field.indexOf(brickOf(e.cell)));
    field.data(i)[brickLocal(e.cell.ix & (kBrickEdge - 1), e.cell.iy & (kBrickEdge - 1),
                             e.cell.itheta & (kBrickEdge - 1))] += e.value;
  }
  for (std::size_t i = 0; i < field.size(); ++i) field.recomputeBox(i);
}

void injectActivity(BrickField& field, const Pose2D& pose, double energy) {
  const PoseCellGeometry& g = field.geometry();
  const double u = g.cellCoordX(pose.x);
  const double v = g.cellCoordY(pose.y);
  const double w = g.cellCoordTheta(pose.theta);
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const double fw = std::floor(w);
  const int i0 = static_cast<int>(fu);
  const int j0 = static_cast<int>(fv);
  const int k0 = static_cast<int>(fw);
  const double ru = u - fu;
  const double rv = v - fv;
  const double rw = w - fw;
  for (int k = 0; k <= 1; ++k) {
    for (int j = 0; j <= 1; ++j) {
      for (int i = 0; i <= 1; ++i) {
        const double weight =
            (i ? ru : 1.0 - ru) * (j ? rv : 1.0 - rv) * (k ? rw : 1.0 - rw) * energy;
        if (weight > 0.0) field.addValue(i0 + i, j0 + j, k0 + k, static_cast<float>(weight));
      }
    }
  }
}

}  // namespace bioloc::posecell
