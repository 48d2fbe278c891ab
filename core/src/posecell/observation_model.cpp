#include "bioloc/core/posecell/observation_model.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include "bioloc/core/posecell/parallel_bricks.hpp"

namespace bioloc::posecell {
namespace {

constexpr int kE = kBrickEdge;
// A row with at least half its cells active is scored as a whole row (strided reads
// the compiler vectorizes); sparser rows score only their active cells.
constexpr int kDenseRow = kE / 2;
// The padded copy is skipped (general path) beyond this many cells (256 MB of float).
constexpr double kMaxPaddedCells = 64.0 * 1024 * 1024;

float powInteger(float x, unsigned n) {
  float result = 1.0f;
  while (n != 0) {
    if ((n & 1U) != 0) result *= x;
    x *= x;
    n >>= 1U;
  }
  return result;
}

}  // namespace

void selectBeams(const LaserScan& scan, std::size_t max_beams, std::vector<std::size_t>& out) {
  out.clear();
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (scan.isValid(i)) out.push_back(i);
  }
  const std::size_t n = out.size();
  if (max_beams == 0 || n <= max_beams) return;
  // In place: index k*n/m + n/(2m) >= k, so reading ahead of the write position is safe.
  for (std::size_t k = 0; k < max_beams; ++k) {
    out[k] = out[(2 * k + 1) * n / (2 * max_beams)];
  }
  out.resize(max_beams);
}

ObservationModel::ObservationModel(const LikelihoodGrid& grid, const PoseCellGeometry& cells)
    : grid_(grid), cells_(cells) {
  const GridGeometry& g = grid_.geometry();
  const double r = cells.cell_size_xy / g.resolution;
  const bool whole = std::abs(r - std::round(r)) < 1e-9 && std::round(r) >= 1.0;
  const bool aligned = std::abs(cells.origin_x - g.origin_x) < 1e-9 * g.resolution &&
                       std::abs(cells.origin_y - g.origin_y) < 1e-9 * g.resolution;
  ratio_ = whole && aligned ? static_cast<int>(std::lround(r)) : 0;
  layer_cos_.resize(static_cast<std::size_t>(cells.ntheta));
  layer_sin_.resize(static_cast<std::size_t>(cells.ntheta));
  for (int t = 0; t < cells.ntheta; ++t) {
    layer_cos_[static_cast<std::size_t>(t)] = std::cos(t * cells.cell_size_theta);
    layer_sin_[static_cast<std::size_t>(t)] = std::sin(t * cells.cell_size_theta);
  }
}

void ObservationModel::ensurePadding(double reach_m) {
  if (ratio_ == 0) return;
  const GridGeometry& g = grid_.geometry();
  // Endpoints reach reach_m from a cell centre; whole-row scoring reads up to 8 cells past
  // the network's edge, which itself may overhang the grid by one cell.
  const int needed = static_cast<int>(std::ceil(reach_m / g.resolution)) + 9 * ratio_ + 2;
  if (needed <= pad_) return;
  const double cells = (g.width + 2.0 * needed) * (g.height + 2.0 * needed);
  if (cells > kMaxPaddedCells) {
    ratio_ = 0;  // too large a copy: fall back to bounds-checked reads for good
    padded_.clear();
    padded_.shrink_to_fit();
    return;
  }
  pad_ = needed;
  padded_width_ = g.width + 2 * pad_;
  padded_.assign(static_cast<std::size_t>(cells), grid_.outside_value);
  for (int iy = 0; iy < g.height; ++iy) {
    std::copy_n(grid_.values.cells.begin() + static_cast<std::ptrdiff_t>(iy) * g.width, g.width,
                padded_.begin() + static_cast<std::ptrdiff_t>(iy + pad_) * padded_width_ + pad_);
  }
}

void ObservationModel::prepareScan(const LaserScan& scan, std::size_t max_beams) {
  selectBeams(scan, max_beams, beams_);
  end_x_.resize(beams_.size());
  end_y_.resize(beams_.size());
  double reach = 0.0;
  for (std::size_t k = 0; k < beams_.size(); ++k) {
    const std::size_t i = beams_[k];
    const double r = scan.ranges[i];
    const Pose2D e = compose(scan.sensor_offset,
                             Pose2D{r * std::cos(scan.angle(i)), r * std::sin(scan.angle(i)), 0.0});
    end_x_[k] = e.x;
    end_y_[k] = e.y;
    reach = std::max(reach, std::hypot(e.x, e.y));
  }
  ensurePadding(reach);
}

void ObservationModel::buildOffsets(const BrickField& field) {
  const std::size_t nb = beams_.size();
  const auto nt = static_cast<std::size_t>(cells_.ntheta);
  layer_needed_.assign(static_cast<std::size_t>(field.bricksTheta()), 0);
  for (const std::uint32_t id : field.ids()) {
    layer_needed_[static_cast<std::size_t>(field.brickCoord(id).btheta)] = 1;
  }
  const double res = grid_.geometry().resolution;
  if (ratio_ > 0) {
    offsets_.resize(nt * nb);
  } else {
    grid_dx_.resize(nt * nb);
    grid_dy_.resize(nt * nb);
  }
  const double half = 0.5 * ratio_;
  for (std::size_t t = 0; t < nt; ++t) {
    if (layer_needed_[t >> kBrickShift] == 0) continue;
    const double c = layer_cos_[t];
    const double s = layer_sin_[t];
    for (std::size_t k = 0; k < nb; ++k) {
      const double dx = (c * end_x_[k] - s * end_y_[k]) / res;
      const double dy = (s * end_x_[k] + c * end_y_[k]) / res;
      if (ratio_ > 0) {
        // A cell centre sits at grid coordinate ix * ratio + ratio / 2, so
        // floor(centre + d) = ix * ratio + floor(ratio / 2 + d) exactly.
        const auto ox = static_cast<std::int32_t>(std::floor(half + dx));
        const auto oy = static_cast<std::int32_t>(std::floor(half + dy));
        offsets_[t * nb + k] = oy * padded_width_ + ox;
      } else {
        grid_dx_[t * nb + k] = dx;
        grid_dy_[t * nb + k] = dy;
      }
    }
  }
}

float ObservationModel::cellSum(int ix, int iy, int itheta) const {
  const std::size_t nb = beams_.size();
  float sum = 0.0f;
  if (ratio_ > 0) {
    const float* base = padded_.data() +
                        static_cast<std::ptrdiff_t>(iy * ratio_ + pad_) * padded_width_ +
                        ix * ratio_ + pad_;
    const std::int32_t* off = offsets_.data() + static_cast<std::size_t>(itheta) * nb;
    for (std::size_t k = 0; k < nb; ++k) sum += base[off[k]];
    return sum;
  }
  const GridGeometry& g = grid_.geometry();
  const double gx = (cells_.centerX(ix) - g.origin_x) / g.resolution;
  const double gy = (cells_.centerY(iy) - g.origin_y) / g.resolution;
  const double* dx = grid_dx_.data() + static_cast<std::size_t>(itheta) * nb;
  const double* dy = grid_dy_.data() + static_cast<std::size_t>(itheta) * nb;
  for (std::size_t k = 0; k < nb; ++k) {
    const CellIndex c{static_cast<int>(std::floor(gx + dx[k])),
                      static_cast<int>(std::floor(gy + dy[k]))};
    sum += g.contains(c) ? grid_.values.cells[g.offset(c)] : grid_.outside_value;
  }
  return sum;
}

__attribute__((target_clones("avx2", "default"))) void ObservationModel::rowSums(
    int ix0, int iy, int itheta, float* sums) const {
  const std::size_t nb = beams_.size();
  const float* base = padded_.data() +
                      static_cast<std::ptrdiff_t>(iy * ratio_ + pad_) * padded_width_ +
                      ix0 * ratio_ + pad_;
  const std::int32_t* off = offsets_.data() + static_cast<std::size_t>(itheta) * nb;
  float acc[kE] = {};
  // Same summation order per cell as cellSum(), so both paths give the same bits.
  if (ratio_ == 2) {
    for (std::size_t k = 0; k < nb; ++k) {
      const float* g = base + off[k];
      for (int lx = 0; lx < kE; ++lx) acc[lx] += g[2 * lx];
    }
  } else {
    const int r = ratio_;
    for (std::size_t k = 0; k < nb; ++k) {
      const float* g = base + off[k];
      for (int lx = 0; lx < kE; ++lx) acc[lx] += g[r * lx];
    }
  }
  std::copy_n(acc, kE, sums);
}

ObservationOutcome ObservationModel::apply(const LaserScan& scan, double gamma,
                                           std::size_t max_beams, BrickField& field) {
  ObservationOutcome outcome;
  if (field.empty()) return outcome;
  prepareScan(scan, max_beams);
  outcome.beams = beams_.size();
  if (beams_.empty()) return outcome;
  buildOffsets(field);

  const std::size_t n = field.size();
  sums_.resize(n * kBrickCells);
  brick_max_.resize(n);
  forBricks(
      n,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i != end; ++i) {
          const BrickCoord b = field.brickCoord(field.id(i));
          const float* cells = field.data(i);
          float* sums = sums_.data() + i * kBrickCells;
          float best = 0.0f;
          for (int lt = 0; lt < kE; ++lt) {
            const int it = b.btheta * kE + lt;
            if (it >= cells_.ntheta) break;
            for (int ly = 0; ly < kE; ++ly) {
              const int row = brickLocal(0, ly, lt);
              int active = 0;
              for (int lx = 0; lx < kE; ++lx) active += cells[row + lx] != 0.0f ? 1 : 0;
              if (active == 0) continue;
              const int iy = b.by * kE + ly;
              if (ratio_ > 0 && active >= kDenseRow) {
                rowSums(b.bx * kE, iy, it, sums + row);
              } else {
                for (int lx = 0; lx < kE; ++lx) {
                  if (cells[row + lx] != 0.0f) sums[row + lx] = cellSum(b.bx * kE + lx, iy, it);
                }
              }
              for (int lx = 0; lx < kE; ++lx) {
                if (cells[row + lx] != 0.0f) best = std::max(best, sums[row + lx]);
              }
            }
          }
          brick_max_[i] = best;
        }
      },
      1);
  const float max_sum = *std::max_element(brick_max_.begin(), brick_max_.end());
  outcome.max_likelihood = max_sum / static_cast<double>(beams_.size());
  if (!(max_sum > 0.0f)) {
    field.clear();
    outcome.activity_died = true;
    return outcome;
  }

  const float inv = 1.0f / max_sum;
  const double rounded = std::round(gamma);
  const bool integer_power = std::abs(gamma - rounded) < 1e-12 && rounded <= 64.0;
  const auto power = static_cast<unsigned>(rounded);
  const auto gamma_f = static_cast<float>(gamma);
  keep_.resize(n);
  forBricks(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) {
      float* cells = field.data(i);
      const float* sums = sums_.data() + i * kBrickCells;
      bool any = false;
      for (int k = 0; k < kBrickCells; ++k) {
        if (cells[k] == 0.0f) continue;
        const float ratio = sums[k] * inv;
        const float w = integer_power ? powInteger(ratio, power) : std::pow(ratio, gamma_f);
        cells[k] *= w;
        any |= cells[k] != 0.0f;
      }
      keep_[i] = any ? 1 : 0;
    }
  });
  field.compact(keep_);
  if (field.empty()) outcome.activity_died = true;
  return outcome;
}

}  // namespace bioloc::posecell
