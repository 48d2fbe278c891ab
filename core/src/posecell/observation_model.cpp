#include "bioloc/core/posecell/observation_model.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>

#include "bioloc/core/detail/parallel_loops.hpp"
#include "bioloc/core/posecell/detail/parallel_bricks.hpp"

namespace bioloc::posecell {
namespace {

constexpr int kE = kBrickEdge;
// A row with at least half its cells active is scored as a whole row (one vector load
// per beam); sparser rows score only their active cells.
constexpr int kDenseRow = kE / 2;
// Scoring fewer bricks than this runs on the calling thread (a tracking packet's few
// partly filled bricks cost less than waking a worker).
constexpr std::size_t kSerialBricksObserved = 8;
// Independent partial sums over the beams of one cell.
constexpr std::size_t kPartials = 4;
// The padded copy may hold this many times the grid's cells (and at least
// kMinPaddedBudget): enough to cover a LiDAR's reach around a building-sized map, a bounded
// share of a campus-sized one. Beyond the pad, reads are bounds-checked (same values).
constexpr double kPaddedBudgetFactor = 1.5;
constexpr double kMinPaddedBudget = 16.0 * 1024 * 1024;
// The copy made with the model (so that a large map pays for it in setup, not in its first
// update) covers a reach of kInitialReach metres, within the same budget but at least
// kMinInitialBudget cells: a longer reach grows it on the first scan that needs it.
constexpr double kInitialReach = 30.0;
constexpr double kMinInitialBudget = 1024.0 * 1024;
// A pad that must grow at least doubles, so a run whose beams reach farther and farther
// copies the grid a few times, not once per longer beam.
constexpr int kMinPad = 64;
// Padded rows per task when copying the grid.
constexpr std::size_t kPadRowGrain = 16;

// floor(a / b) for b > 0, whatever the sign of a.
std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// The largest pad p with (width + 2p + ratio) (height + 2p) <= the budget, which is
// factor times the grid's cells but at least least_cells.
int largestPad(const GridGeometry& g, int ratio, double least_cells) {
  const double budget = std::max(kPaddedBudgetFactor * static_cast<double>(g.size()), least_cells);
  const double w = g.width + ratio;  // whole columns per residue may add up to ratio - 1
  const double h = g.height;
  // 4p^2 + 2p (w + h) + w h - budget <= 0.
  const double disc = (w + h) * (w + h) - 4.0 * (w * h - budget);
  const double p = disc > 0.0 ? (std::sqrt(disc) - (w + h)) / 4.0 : 0.0;
  return static_cast<int>(std::max(0.0, std::floor(p)));
}

// The pad that lets every read of a reach of reach_m metres stay inside the copy: whole-row
// scoring reads up to 8 cells past the network's edge, which itself may overhang the grid
// by one cell.
// Offsets (grid cells) beyond any pad: what an astronomical endpoint is clamped to.
constexpr double kFarOffsetCells = 1e8;

int padFor(double reach_m, const GridGeometry& g, int ratio) {
  const double cells = std::ceil(reach_m / g.resolution) + 9.0 * ratio + 2.0;
  // An astronomical (or infinite) reach asks for more than any budget allows.
  constexpr double kBeyondAnyBudget = 1e9;
  return cells < kBeyondAnyBudget ? static_cast<int>(cells) : static_cast<int>(kBeyondAnyBudget);
}

// cells *= (sums * inv)^n over a row of 8, n by repeated squaring lane by lane (each
// active lane sees exactly the products of a scalar power); inactive lanes hold 0 and
// their sums are not read as numbers. Returns whether a cell stays nonzero.
__attribute__((target_clones("avx2", "default"))) bool sharpenRow(float* cells, const float* sums,
                                                                  float inv, unsigned n) {
  float x[kE];
  float w[kE];
  for (int lx = 0; lx < kE; ++lx) {
    x[lx] = cells[lx] != 0.0f ? sums[lx] * inv : 0.0f;
    w[lx] = 1.0f;
  }
  for (; n != 0; n >>= 1U) {
    if ((n & 1U) != 0) {
      for (int lx = 0; lx < kE; ++lx) w[lx] *= x[lx];
    }
    for (int lx = 0; lx < kE; ++lx) x[lx] *= x[lx];
  }
  bool any = false;
  for (int lx = 0; lx < kE; ++lx) {
    cells[lx] *= w[lx];
    any |= cells[lx] != 0.0f;
  }
  return any;
}

}  // namespace

void selectBeams(const LaserScan& scan, std::size_t max_beams, std::vector<std::size_t>& out) {
  // Every index is written and kept when its beam is valid: no branch to mispredict.
  const std::size_t count = scan.ranges.size();
  out.resize(count);
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    out[n] = i;
    n += scan.isValid(i) ? 1 : 0;
  }
  out.resize(n);
  if (max_beams == 0 || n <= max_beams) return;
  // In place: index k*n/m + n/(2m) >= k, so reading ahead of the write position is safe.
  for (std::size_t k = 0; k < max_beams; ++k) {
    out[k] = out[(2 * k + 1) * n / (2 * max_beams)];
  }
  out.resize(max_beams);
}

ObservationModel::ObservationModel(SharedLikelihoodGrid grid, const PoseCellGeometry& cells)
    : grid_(std::move(grid)), cells_(cells) {
  const GridGeometry& g = grid_->geometry();
  const double r = cells.cell_size_xy / g.resolution;
  const bool whole = std::abs(r - std::round(r)) < 1e-9 && std::round(r) >= 1.0;
  const bool aligned = std::abs(cells.origin_x - g.origin_x) < 1e-9 * g.resolution &&
                       std::abs(cells.origin_y - g.origin_y) < 1e-9 * g.resolution;
  ratio_ = whole && aligned ? static_cast<int>(std::lround(r)) : 0;
  ratio_shift_ = ratio_ > 0 && std::has_single_bit(static_cast<unsigned>(ratio_))
                     ? std::countr_zero(static_cast<unsigned>(ratio_))
                     : -1;
  if (ratio_ > 0) {
    max_pad_ = largestPad(g, ratio_, kMinPaddedBudget);
    copyPadded(std::min(
        {max_pad_, largestPad(g, ratio_, kMinInitialBudget), padFor(kInitialReach, g, ratio_)}));
  }
  layer_cos_.resize(static_cast<std::size_t>(cells.ntheta));
  layer_sin_.resize(static_cast<std::size_t>(cells.ntheta));
  for (int t = 0; t < cells.ntheta; ++t) {
    layer_cos_[static_cast<std::size_t>(t)] = std::cos(t * cells.cell_size_theta);
    layer_sin_[static_cast<std::size_t>(t)] = std::sin(t * cells.cell_size_theta);
  }
}

void ObservationModel::ensurePadding(double reach_m) {
  if (ratio_ == 0) return;
  // Bricks whose reads would leave the pad are scored with bounds checks instead
  // (brickInsidePad()), so the pad never needs to exceed the budget.
  const int needed = padFor(reach_m, grid_->geometry(), ratio_);
  if (needed <= pad_ || pad_ == max_pad_) return;
  copyPadded(std::min(max_pad_, std::max({needed, 2 * pad_, kMinPad})));
}

void ObservationModel::copyPadded(int pad) {
  const GridGeometry& g = grid_->geometry();
  const int r = ratio_;
  const int width = (g.width + 2 * pad + r - 1) / r * r;  // whole columns per residue
  const int height = g.height + 2 * pad;
  pad_ = pad;
  padded_width_ = width / r;
  padded_height_ = height;
  residue_plane_ = static_cast<std::ptrdiff_t>(padded_width_) * height;
  // Column x of the padded grid goes to residue plane x % r, column x / r: the cells of a
  // network row (x = ix * r + const) then read consecutive floats. Rows are independent.
  padded_.clear();  // a grown copy needs none of the old contents
  padded_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  const float outside = grid_->outside_value;
  parallelFor(
      static_cast<std::size_t>(height), kPadRowGrain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t y = begin; y != end; ++y) {
          const int iy = static_cast<int>(y) - pad;
          const bool on_grid = iy >= 0 && iy < g.height;
          const float* src =
              on_grid ? grid_->values.cells.data() + static_cast<std::ptrdiff_t>(iy) * g.width
                      : nullptr;
          for (int residue = 0; residue < r; ++residue) {
            float* out = padded_.data() + residue * residue_plane_ +
                         static_cast<std::ptrdiff_t>(y) * padded_width_;
            // Plane column c holds grid column c * r + residue - pad: the grid's columns
            // are [first, last) here, the outside value elsewhere.
            int first = padded_width_;
            int last = padded_width_;
            if (on_grid) {
              first = std::max(0, static_cast<int>(floorDiv(pad - residue + r - 1, r)));
              last = std::min(padded_width_,
                              static_cast<int>(floorDiv(g.width - 1 + pad - residue, r)) + 1);
              first = std::min(first, last);
            }
            std::fill(out, out + first, outside);
            for (int c = first; c < last; ++c) out[c] = src[c * r + residue - pad];
            std::fill(out + last, out + padded_width_, outside);
          }
        }
      });
}

void ObservationModel::prepareScan(const LaserScan& scan, std::size_t max_beams) {
  selectBeams(scan, max_beams, beams_);
  endpoints_.compute(scan, beams_, end_x_, end_y_);
  double reach2 = 0.0;
  for (std::size_t k = 0; k < beams_.size(); ++k) {
    reach2 = std::max(reach2, end_x_[k] * end_x_[k] + end_y_[k] * end_y_[k]);
  }
  ensurePadding(std::sqrt(reach2));
}

void ObservationModel::markLayers(const BrickField& field) {
  // Only the layers a brick box can reach: a packet spans a few of the 72, and each
  // layer costs a rotation per beam.
  layer_needed_.assign(static_cast<std::size_t>(cells_.ntheta), 0);
  for (std::size_t i = 0; i < field.size(); ++i) {
    const BrickBox& box = field.box(i);
    if (box.empty()) continue;
    const int t0 = field.brickCoord(field.id(i)).btheta * kE;
    for (int lt = box.lo[2]; lt <= box.hi[2] && t0 + lt < cells_.ntheta; ++lt) {
      layer_needed_[static_cast<std::size_t>(t0 + lt)] = 1;
    }
  }
}

// Cloned for AVX2 where the CPU has it (std::floor in one instruction); no FMA, so both
// clones round alike.
__attribute__((target_clones("avx2", "default"))) void ObservationModel::buildOffsets() {
  const std::size_t nb = beams_.size();
  const auto nt = static_cast<std::size_t>(cells_.ntheta);
  const double res = grid_->geometry().resolution;
  grid_dx_.resize(nt * nb);
  grid_dy_.resize(nt * nb);
  if (ratio_ > 0) {
    offsets_.resize(nt * nb);
    offset_x_.resize(nt * nb);
    offset_y_.resize(nt * nb);
    reach_ = OffsetReach{};
  }
  const double half = 0.5 * ratio_;
  const double* ex = end_x_.data();
  const double* ey = end_y_.data();
  for (std::size_t t = 0; t < nt; ++t) {
    if (layer_needed_[t] == 0) continue;
    const double c = layer_cos_[t];
    const double s = layer_sin_[t];
    // The rotated endpoints in grid cells first: a loop of divisions alone runs 4 beams
    // per instruction. On the general path they are the table.
    double* gdx = grid_dx_.data() + t * nb;
    double* gdy = grid_dy_.data() + t * nb;
    for (std::size_t k = 0; k < nb; ++k) {
      gdx[k] = (c * ex[k] - s * ey[k]) / res;
      gdy[k] = (s * ex[k] + c * ey[k]) / res;
    }
    if (ratio_ == 0) continue;
    std::int32_t* offsets = offsets_.data() + t * nb;
    std::int32_t* offset_x = offset_x_.data() + t * nb;
    std::int32_t* offset_y = offset_y_.data() + t * nb;
    for (std::size_t k = 0; k < nb; ++k) {
      // A cell centre sits at grid coordinate ix * ratio + ratio / 2, so
      // floor(centre + d) = ix * ratio + floor(ratio / 2 + d) exactly. Padded column
      // ix * ratio + pad + ox lies in residue plane (pad + ox) % ratio, at column
      // ix + (pad + ox) / ratio (pad + ox >= 0: the pad exceeds the reach).
      // An astronomical endpoint is clamped far outside any pad (its bricks take the
      // bounds-checked path) instead of overflowing the cast.
      const auto ox = static_cast<std::int32_t>(
          std::clamp(std::floor(half + gdx[k]), -kFarOffsetCells, kFarOffsetCells));
      const auto oy = static_cast<std::int32_t>(
          std::clamp(std::floor(half + gdy[k]), -kFarOffsetCells, kFarOffsetCells));
      const std::int64_t x = pad_ + ox;
      // floor(x / ratio) and its remainder; a shift for a power of two (an arithmetic
      // shift floors negative x too), which saves a division per read.
      const std::int64_t column = ratio_shift_ >= 0 ? x >> ratio_shift_ : floorDiv(x, ratio_);
      const std::int64_t residue = x - column * ratio_;
      // Used only by bricks whose reads all stay inside the pad, where it fits in 32 bits.
      offsets[k] = static_cast<std::int32_t>(
          residue * residue_plane_ + static_cast<std::int64_t>(oy) * padded_width_ + column);
      offset_x[k] = ox;
      offset_y[k] = oy;
      reach_.lo_x = std::min(reach_.lo_x, ox);
      reach_.hi_x = std::max(reach_.hi_x, ox);
      reach_.lo_y = std::min(reach_.lo_y, oy);
      reach_.hi_y = std::max(reach_.hi_y, oy);
    }
  }
}

float ObservationModel::cellSum(int ix, int iy, int itheta) const {
  const std::size_t nb = beams_.size();
  // Beam k goes to partial sum k % 4 (independent adds, so the loads do not wait on one
  // another), then (s0 + s1) + (s2 + s3): the order of rowSums(), hence the same bits.
  float s[kPartials] = {};
  if (ratio_ > 0) {
    const float* base = rowBase(ix, iy);
    const std::int32_t* off = offsets_.data() + static_cast<std::size_t>(itheta) * nb;
    std::size_t k = 0;
    for (; k + kPartials <= nb; k += kPartials) {
      for (std::size_t j = 0; j < kPartials; ++j) s[j] += base[off[k + j]];
    }
    for (; k < nb; ++k) s[k % kPartials] += base[off[k]];
    return (s[0] + s[1]) + (s[2] + s[3]);
  }
  const GridGeometry& g = grid_->geometry();
  const double gx = (cells_.centerX(ix) - g.origin_x) / g.resolution;
  const double gy = (cells_.centerY(iy) - g.origin_y) / g.resolution;
  const double* dx = grid_dx_.data() + static_cast<std::size_t>(itheta) * nb;
  const double* dy = grid_dy_.data() + static_cast<std::size_t>(itheta) * nb;
  for (std::size_t k = 0; k < nb; ++k) {
    const CellIndex c{static_cast<int>(std::floor(gx + dx[k])),
                      static_cast<int>(std::floor(gy + dy[k]))};
    s[k % kPartials] += g.contains(c) ? grid_->values.cells[g.offset(c)] : grid_->outside_value;
  }
  return (s[0] + s[1]) + (s[2] + s[3]);
}

bool ObservationModel::brickInsidePad(const BrickCoord& b) const {
  if (reach_.lo_x > reach_.hi_x) return true;  // no beam on any needed layer
  const std::int64_t r = ratio_;
  const std::int64_t x0 = static_cast<std::int64_t>(b.bx) * kE * r + pad_ + reach_.lo_x;
  const std::int64_t x1 = (static_cast<std::int64_t>(b.bx) * kE + kE - 1) * r + pad_ + reach_.hi_x;
  const std::int64_t y0 = static_cast<std::int64_t>(b.by) * kE * r + pad_ + reach_.lo_y;
  const std::int64_t y1 = (static_cast<std::int64_t>(b.by) * kE + kE - 1) * r + pad_ + reach_.hi_y;
  return x0 >= 0 && y0 >= 0 && x1 < static_cast<std::int64_t>(padded_width_) * r &&
         y1 < padded_height_;
}

float ObservationModel::cellSumChecked(int ix, int iy, int itheta) const {
  // The cellSum() of a pad as large as the reach: the same grid values (the outside value
  // beyond the copy), in the same order.
  const std::size_t nb = beams_.size();
  const std::int64_t r = ratio_;
  const std::int64_t width = static_cast<std::int64_t>(padded_width_) * r;
  const std::int64_t cx = static_cast<std::int64_t>(ix) * r + pad_;
  const std::int64_t cy = static_cast<std::int64_t>(iy) * r + pad_;
  const std::int32_t* ox = offset_x_.data() + static_cast<std::size_t>(itheta) * nb;
  const std::int32_t* oy = offset_y_.data() + static_cast<std::size_t>(itheta) * nb;
  float s[kPartials] = {};
  for (std::size_t k = 0; k < nb; ++k) {
    const std::int64_t x = cx + ox[k];
    const std::int64_t y = cy + oy[k];
    const bool inside = x >= 0 && y >= 0 && x < width && y < padded_height_;
    s[k % kPartials] += inside ? padded_[static_cast<std::size_t>((x % r) * residue_plane_ +
                                                                  y * padded_width_ + x / r)]
                               : grid_->outside_value;
  }
  return (s[0] + s[1]) + (s[2] + s[3]);
}

std::size_t ObservationModel::prepareAllLayers(const LaserScan& scan, std::size_t max_beams) {
  prepareScan(scan, max_beams);
  if (beams_.empty()) return 0;
  layer_needed_.assign(static_cast<std::size_t>(cells_.ntheta), 1);
  buildOffsets();
  return beams_.size();
}

float ObservationModel::cellScore(int ix, int iy, int itheta) const {
  return ratio_ > 0 ? cellSumChecked(ix, iy, itheta) : cellSum(ix, iy, itheta);
}

std::int64_t ObservationModel::readSpan(int cells) const {
  const GridGeometry& g = grid_->geometry();
  if (ratio_ > 0) return static_cast<std::int64_t>(cells - 1) * ratio_ + 1;
  // floor(a + d) - floor(b + d) <= a - b + 1, plus a margin for the rounding of a and b.
  return static_cast<std::int64_t>(
             std::ceil((cells - 1) * cells_.cell_size_xy / g.resolution + 1e-6)) +
         1;
}

std::uint64_t ObservationModel::blockBound(const PooledLikelihood& pooled, int ix0, int iy0,
                                           int ix1, int iy1, int itheta) const {
  const std::size_t nb = beams_.size();
  const auto t = static_cast<std::size_t>(itheta);
  // Never ruled out: more than any sum of nb look-ups.
  const std::uint64_t unbounded = static_cast<std::uint64_t>(nb + 1) * 255U;
  std::uint64_t sum = 0;
  if (ratio_ > 0) {
    // Cell ix reads grid column ix * ratio + offset_x (cellSumChecked()): the block's reads
    // of a beam are columns [ix0 r + ox, ix1 r + ox], the same span for every beam.
    const std::int64_t r = ratio_;
    const int h = std::max(1, ceilLog2(std::max<std::int64_t>(ix1 - ix0, iy1 - iy0) * r + 1));
    if (h > pooled.levels()) return unbounded;
    const std::int32_t* ox = offset_x_.data() + t * nb;
    const std::int32_t* oy = offset_y_.data() + t * nb;
    const std::int64_t x0 = ix0 * r;
    const std::int64_t y0 = iy0 * r;
    for (std::size_t k = 0; k < nb; ++k) sum += pooled.bound(x0 + ox[k], y0 + oy[k], h);
    return sum;
  }
  // General path: cell ix reads column floor(gx(ix) + dx) (cellSum()), non-decreasing in
  // ix, so the block's reads lie between those of its first and last cells.
  const GridGeometry& g = grid_->geometry();
  const double gx0 = (cells_.centerX(ix0) - g.origin_x) / g.resolution;
  const double gx1 = (cells_.centerX(ix1) - g.origin_x) / g.resolution;
  const double gy0 = (cells_.centerY(iy0) - g.origin_y) / g.resolution;
  const double gy1 = (cells_.centerY(iy1) - g.origin_y) / g.resolution;
  const double* dx = grid_dx_.data() + t * nb;
  const double* dy = grid_dy_.data() + t * nb;
  for (std::size_t k = 0; k < nb; ++k) {
    const auto x0 = static_cast<std::int64_t>(std::floor(gx0 + dx[k]));
    const auto x1 = static_cast<std::int64_t>(std::floor(gx1 + dx[k]));
    const auto y0 = static_cast<std::int64_t>(std::floor(gy0 + dy[k]));
    const auto y1 = static_cast<std::int64_t>(std::floor(gy1 + dy[k]));
    const int h = std::max(1, ceilLog2(std::max(x1 - x0, y1 - y0) + 1));
    if (h > pooled.levels()) return unbounded;
    sum += pooled.bound(x0, y0, h);
  }
  return sum;
}

void ObservationModel::rowOfBlockBounds(const PooledLikelihood& pooled, int level, int by,
                                        int blocks, int itheta, std::uint64_t* sums) const {
  const int side = 1 << level;
  const int iy0 = by * side;
  const int iy1 = std::min(cells_.ny - 1, iy0 + side - 1);
  const int h = std::max(1, ceilLog2(static_cast<std::int64_t>(side - 1) * ratio_ + 1));
  if (ratio_ == 0 || h > pooled.levels()) {
    for (int bx = 0; bx < blocks; ++bx) {
      const int ix0 = bx * side;
      sums[bx] = blockBound(pooled, ix0, iy0, std::min(cells_.nx - 1, ix0 + side - 1), iy1, itheta);
    }
    return;
  }
  const std::size_t nb = beams_.size();
  const auto t = static_cast<std::size_t>(itheta);
  const std::int32_t* ox = offset_x_.data() + t * nb;
  const std::int32_t* oy = offset_y_.data() + t * nb;
  const std::int64_t step = static_cast<std::int64_t>(side) * ratio_;
  const std::int64_t y0 = static_cast<std::int64_t>(iy0) * ratio_;
  std::fill(sums, sums + blocks, std::uint64_t{0});
  for (std::size_t k = 0; k < nb; ++k) {
    const std::int64_t y = y0 + oy[k];
    std::int64_t x = ox[k];
    for (int bx = 0; bx < blocks; ++bx, x += step) sums[bx] += pooled.bound(x, y, h);
  }
}

namespace {

// acc[lx] += g[lx] for the 8 cells of a row: one beam's reads, consecutive floats.
[[gnu::always_inline]] inline void addRow(float* acc, const float* g) {
  for (int lx = 0; lx < kE; ++lx) acc[lx] += g[lx];
}

[[gnu::always_inline]] inline void sumRow(const float* base, const std::int32_t* off,
                                          std::size_t nb, float* sums) {
  float acc[kPartials][kE] = {};
  std::size_t k = 0;
  for (; k + kPartials <= nb; k += kPartials) {
    for (std::size_t j = 0; j < kPartials; ++j) addRow(acc[j], base + off[k + j]);
  }
  for (; k < nb; ++k) addRow(acc[k % kPartials], base + off[k]);
  for (int lx = 0; lx < kE; ++lx) sums[lx] = (acc[0][lx] + acc[1][lx]) + (acc[2][lx] + acc[3][lx]);
}

}  // namespace

__attribute__((target_clones("avx2", "default"))) void ObservationModel::rowSums(
    int ix0, int iy, int itheta, float* sums) const {
  const std::size_t nb = beams_.size();
  const std::int32_t* off = offsets_.data() + static_cast<std::size_t>(itheta) * nb;
  // Same partial sums and order per cell as cellSum(), so both paths give the same bits.
  sumRow(rowBase(ix0, iy), off, nb, sums);
}

// After rowSums(): clang does not allow a multiversioned function to be used before its
// definition.
void ObservationModel::blockScores(int ix0, int iy0, int itheta, float* scores) const {
  const bool rows = ratio_ > 0 && brickInsidePad(BrickCoord{ix0 / kE, iy0 / kE, 0});
  for (int ly = 0; ly < kE; ++ly) {
    const int iy = iy0 + ly;
    float* out = scores + ly * kE;
    if (iy >= cells_.ny) {
      std::fill(out, out + kE, 0.0f);
      continue;
    }
    if (rows) rowSums(ix0, iy, itheta, out);
    for (int lx = 0; lx < kE; ++lx) {
      const int ix = ix0 + lx;
      if (ix >= cells_.nx) {
        out[lx] = 0.0f;
      } else if (!rows) {
        out[lx] = cellScore(ix, iy, itheta);
      }
    }
  }
}

ObservationOutcome ObservationModel::apply(const LaserScan& scan, double gamma,
                                           std::size_t max_beams, BrickField& field) {
  ObservationOutcome outcome;
  if (field.empty()) return outcome;
  prepareScan(scan, max_beams);
  outcome.beams = beams_.size();
  if (beams_.empty()) return outcome;
  markLayers(field);
  buildOffsets();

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
          // Rows outside the box are all zero.
          const BrickBox& box = field.box(i);
          // Whole rows and unchecked reads where every beam stays inside the padded copy.
          const bool fast = ratio_ > 0 && brickInsidePad(b);
          for (int lt = box.lo[2]; lt <= box.hi[2]; ++lt) {
            const int it = b.btheta * kE + lt;
            if (it >= cells_.ntheta) break;
            for (int ly = box.lo[1]; ly <= box.hi[1]; ++ly) {
              const int row = brickLocal(0, ly, lt);
              int active = 0;
              for (int lx = 0; lx < kE; ++lx) active += cells[row + lx] != 0.0f ? 1 : 0;
              if (active == 0) continue;
              const int iy = b.by * kE + ly;
              if (fast && active >= kDenseRow) {
                rowSums(b.bx * kE, iy, it, sums + row);
              } else {
                for (int lx = 0; lx < kE; ++lx) {
                  if (cells[row + lx] == 0.0f) continue;
                  const int ix = b.bx * kE + lx;
                  sums[row + lx] =
                      fast || ratio_ == 0 ? cellSum(ix, iy, it) : cellSumChecked(ix, iy, it);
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
      kSerialBricksObserved);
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
      const BrickBox& box = field.box(i);
      for (int lt = box.lo[2]; lt <= box.hi[2]; ++lt) {
        for (int ly = box.lo[1]; ly <= box.hi[1]; ++ly) {
          const int row = brickLocal(0, ly, lt);
          if (integer_power) {
            any |= sharpenRow(cells + row, sums + row, inv, power);
            continue;
          }
          for (int k = row; k < row + kE; ++k) {
            if (cells[k] == 0.0f) continue;
            cells[k] *= std::pow(sums[k] * inv, gamma_f);
            any |= cells[k] != 0.0f;
          }
        }
      }
      keep_[i] = any ? 1 : 0;
    }
  });
  field.compact(keep_);
  if (field.empty()) outcome.activity_died = true;
  return outcome;
}

}  // namespace bioloc::posecell
