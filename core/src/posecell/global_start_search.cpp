#include "bioloc/core/posecell/detail/global_start_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bioloc/core/detail/parallel_loops.hpp"

namespace bioloc::posecell {
namespace {

// Blocks popped and expanded together (their children are bounded in parallel). The batch
// is chosen from the bounds alone, so its size changes the work, never the kept cells.
constexpr std::size_t kBatch = 256;
// Batch blocks per task.
constexpr std::size_t kBatchGrain = 8;
// Children of a block: 2 x 2 blocks of the level below, same theta layer.
constexpr int kChildren = 4;
// A block of kDenseLevel: its side in cells and in bricks, its cells.
constexpr int kDenseSide = 1 << GlobalStartSearch::kDenseLevel;
constexpr int kDenseBricks = kDenseSide / kBrickEdge;
constexpr std::size_t kDenseCells = static_cast<std::size_t>(kDenseSide) * kDenseSide;
constexpr std::size_t kBrickFootprint = static_cast<std::size_t>(kBrickEdge) * kBrickEdge;
static_assert(kDenseBricks >= 1 && kDenseBricks * kBrickEdge == kDenseSide,
              "blockScores() scores whole brick footprints");
static_assert(GlobalStartSearch::kDenseLevel <= GlobalStartSearch::kTopLevel);
static_assert(GlobalStartSearch::kDenseLevel >= 1, "no block is split into single cells");

}  // namespace

GlobalStartSearch::GlobalStartSearch(const LikelihoodGrid& grid, const ObservationModel& model,
                                     const PoseCellGeometry& cells)
    : cells_(cells),
      // From the window of the finest blocks bounded (kDenseLevel) to that of the coarsest.
      pooled_(grid, std::max(1, ceilLog2(model.readSpan(1 << kDenseLevel))),
              std::max(1, ceilLog2(model.readSpan(1 << kTopLevel)))),
      top_level_(kTopLevel) {}

void GlobalStartSearch::setFreeCells(const std::vector<std::uint8_t>& free) {
  free_.assign(static_cast<std::size_t>(top_level_) + 1, {});
  level_nx_.assign(free_.size(), 0);
  level_ny_.assign(free_.size(), 0);
  free_[0] = free;
  level_nx_[0] = cells_.nx;
  level_ny_[0] = cells_.ny;
  free_xy_ = static_cast<std::size_t>(std::count(free.begin(), free.end(), std::uint8_t{1}));
  for (std::size_t k = 1; k < free_.size(); ++k) {
    const int cnx = level_nx_[k - 1];
    const int cny = level_ny_[k - 1];
    const int nx = (cnx + 1) / 2;
    const int ny = (cny + 1) / 2;
    level_nx_[k] = nx;
    level_ny_[k] = ny;
    std::vector<std::uint8_t>& out = free_[k];
    out.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0);
    const std::vector<std::uint8_t>& below = free_[k - 1];
    for (int y = 0; y < cny; ++y) {
      for (int x = 0; x < cnx; ++x) {
        if (below[static_cast<std::size_t>(y) * cnx + x] != 0) {
          out[static_cast<std::size_t>(y / 2) * nx + x / 2] = 1;
        }
      }
    }
  }
}

bool GlobalStartSearch::blockFree(int level, std::int64_t bx, std::int64_t by) const {
  const auto k = static_cast<std::size_t>(level);
  if (bx >= level_nx_[k] || by >= level_ny_[k]) return false;
  return free_[k][static_cast<std::size_t>(by) * static_cast<std::size_t>(level_nx_[k]) +
                  static_cast<std::size_t>(bx)] != 0;
}

double GlobalStartSearch::boundOf(const ObservationModel& model, int level, std::uint32_t bx,
                                  std::uint32_t by, int itheta) const {
  const int ix0 = static_cast<int>(bx) << level;
  const int iy0 = static_cast<int>(by) << level;
  const int ix1 = std::min(cells_.nx - 1, ix0 + (1 << level) - 1);
  const int iy1 = std::min(cells_.ny - 1, iy0 + (1 << level) - 1);
  const std::uint64_t quanta = model.blockBound(pooled_, ix0, iy0, ix1, iy1, itheta);
  return static_cast<double>(quanta) * pooled_.quantum() * slack_;
}

bool GlobalStartSearch::run(ObservationModel& model, const LaserScan& scan, std::size_t max_beams,
                            double ratio, std::size_t max_cells, std::vector<ScoredCell>& kept) {
  kept.clear();
  stats_ = GlobalStartStats{};
  stats_.free_cells = free_xy_ * static_cast<std::size_t>(cells_.ntheta);
  const std::size_t beams = model.prepareAllLayers(scan, max_beams);
  if (beams == 0) return false;
  ratio_ = ratio;
  // A float sum of n terms lies within n units of rounding (2^-24 each) of the exact sum.
  slack_ = 1.0 + static_cast<double>(beams + 2) * std::ldexp(1.0, -23);
  leaves_.clear();
  best_ = 0.0f;
  cap_score_ = 0.0f;
  capped_ = false;
  seedTopLevel(model);
  for (;;) {
    const double t = threshold();
    batch_.clear();
    while (!heap_.empty() && batch_.size() < kBatch && heap_.front().bound >= t &&
           heap_.front().bound > 0.0) {
      std::pop_heap(heap_.begin(), heap_.end(), lowerPriority);
      batch_.push_back(heap_.back());
      heap_.pop_back();
    }
    if (batch_.empty()) break;
    expandBatch(model);
    mergeBatch();
    if (max_cells != 0) capLeaves(max_cells);
  }
  heap_.clear();
  const double t = threshold();
  for (const ScoredCell& c : leaves_) {
    if (c.score > 0.0f && static_cast<double>(c.score) >= t) kept.push_back(c);
  }
  if (max_cells != 0 && kept.size() > max_cells) {
    std::sort(kept.begin(), kept.end(), [](const ScoredCell& a, const ScoredCell& b) {
      if (a.score != b.score) return a.score > b.score;
      if (a.itheta != b.itheta) return a.itheta < b.itheta;
      if (a.iy != b.iy) return a.iy < b.iy;
      return a.ix < b.ix;
    });
    kept.resize(max_cells);
  }
  // Cells are distinct, so the order is total: the same result for any thread count. A
  // serial sort (the campus's first scan keeps 2.3 M cells: about 5 % of its update)
  // because tbb::parallel_sort bypasses the loop wrappers that show TSan TBB's edges.
  std::sort(kept.begin(), kept.end(), [](const ScoredCell& a, const ScoredCell& b) {
    if (a.itheta != b.itheta) return a.itheta < b.itheta;
    if (a.iy != b.iy) return a.iy < b.iy;
    return a.ix < b.ix;
  });
  stats_.kept = kept.size();
  return true;
}

bool GlobalStartSearch::lowerPriority(const Node& a, const Node& b) {
  if (a.bound != b.bound) return a.bound < b.bound;
  if (a.level != b.level) return a.level > b.level;
  if (a.itheta != b.itheta) return a.itheta > b.itheta;
  if (a.by != b.by) return a.by > b.by;
  return a.bx > b.bx;
}

void GlobalStartSearch::seedTopLevel(const ObservationModel& model) {
  const auto k = static_cast<std::size_t>(top_level_);
  const int nx = level_nx_[k];
  const int ny = level_ny_[k];
  const std::size_t rows = static_cast<std::size_t>(ny) * static_cast<std::size_t>(cells_.ntheta);
  // Every block of every row (free or not: a row is bounded in one sweep), then the free ones.
  top_sums_.resize(rows * static_cast<std::size_t>(nx));
  parallelFor(rows, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t row = begin; row != end; ++row) {
      model.rowOfBlockBounds(pooled_, top_level_, static_cast<int>(row % ny), nx,
                             static_cast<int>(row / ny),
                             top_sums_.data() + row * static_cast<std::size_t>(nx));
    }
  });
  heap_.clear();
  for (std::size_t row = 0; row < rows; ++row) {
    const auto by = static_cast<std::uint32_t>(row % ny);
    for (int bx = 0; bx < nx; ++bx) {
      if (free_[k][static_cast<std::size_t>(by) * nx + bx] == 0) continue;
      const double bound =
          static_cast<double>(top_sums_[row * nx + bx]) * pooled_.quantum() * slack_;
      heap_.push_back(Node{bound, static_cast<std::uint32_t>(bx), by,
                           static_cast<std::uint16_t>(row / ny),
                           static_cast<std::uint8_t>(top_level_)});
    }
  }
  stats_.bounded += heap_.size();
  std::make_heap(heap_.begin(), heap_.end(), lowerPriority);
}

void GlobalStartSearch::scoreDenseBlock(const ObservationModel& model, const Node& block, double t,
                                        std::size_t first, DenseBlock& out) {
  // Brick by brick (each a footprint of kBrickEdge x kBrickEdge cells), those on the network
  // only; then the free cells, in brick and row order, and those that pass t.
  float scores[kBrickFootprint];
  out = DenseBlock{};
  out.first = first;
  ScoredCell* leaves = dense_leaves_.data() + first;
  for (int b = 0; b < kDenseBricks * kDenseBricks; ++b) {
    const int ix0 = static_cast<int>(block.bx) * kDenseSide + (b % kDenseBricks) * kBrickEdge;
    const int iy0 = static_cast<int>(block.by) * kDenseSide + (b / kDenseBricks) * kBrickEdge;
    if (ix0 >= cells_.nx || iy0 >= cells_.ny) continue;
    model.blockScores(ix0, iy0, block.itheta, scores);
    for (int ly = 0; ly < kBrickEdge; ++ly) {
      for (int lx = 0; lx < kBrickEdge; ++lx) {
        if (!blockFree(0, ix0 + lx, iy0 + ly)) continue;
        const float score = scores[ly * kBrickEdge + lx];
        ++out.scored;
        out.best = std::max(out.best, score);
        if (score > 0.0f && static_cast<double>(score) >= t) {
          leaves[out.kept++] = ScoredCell{score, ix0 + lx, iy0 + ly, block.itheta};
        }
      }
    }
  }
}

void GlobalStartSearch::expandBatch(const ObservationModel& model) {
  // The threshold of the merge that follows (nothing changes it in between): the dense
  // blocks filter their cells here, in parallel.
  const double t = threshold();
  children_.assign(batch_.size() * kChildren, Child{});
  dense_.assign(batch_.size(), DenseBlock{});
  dense_leaves_.resize(batch_.size() * kDenseCells);
  parallelFor(batch_.size(), kBatchGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t j = begin; j != end; ++j) {
      const Node& parent = batch_[j];
      if (parent.level == kDenseLevel) {
        scoreDenseBlock(model, parent, t, j * kDenseCells, dense_[j]);
        continue;
      }
      const int level = parent.level - 1;
      for (int c = 0; c < kChildren; ++c) {
        const std::uint32_t bx = parent.bx * 2 + static_cast<std::uint32_t>(c & 1);
        const std::uint32_t by = parent.by * 2 + static_cast<std::uint32_t>(c >> 1);
        if (!blockFree(level, bx, by)) continue;
        Child& out = children_[j * kChildren + static_cast<std::size_t>(c)];
        out.valid = true;
        out.node = Node{0.0, bx, by, parent.itheta, static_cast<std::uint8_t>(level)};
        // The parent's bound holds for the child's cells too (children are blocks of
        // kDenseLevel or above: a block of kDenseLevel is scored, never split).
        out.node.bound = std::min(parent.bound, boundOf(model, level, bx, by, parent.itheta));
      }
    }
  });
}

void GlobalStartSearch::mergeBatch() {
  const double t = threshold();
  for (std::size_t j = 0; j < batch_.size(); ++j) {
    const Node& parent = batch_[j];
    if (parent.level == kDenseLevel) {
      const DenseBlock& d = dense_[j];
      stats_.scored += d.scored;
      best_ = std::max(best_, d.best);
      const auto from = dense_leaves_.begin() + static_cast<std::ptrdiff_t>(d.first);
      leaves_.insert(leaves_.end(), from, from + static_cast<std::ptrdiff_t>(d.kept));
      continue;
    }
    for (int k = 0; k < kChildren; ++k) {
      const Child& c = children_[j * kChildren + static_cast<std::size_t>(k)];
      if (!c.valid) continue;
      const Node& n = c.node;
      ++stats_.bounded;
      if (n.bound >= t && n.bound > 0.0) {
        heap_.push_back(n);
        std::push_heap(heap_.begin(), heap_.end(), lowerPriority);
      }
    }
  }
}

double GlobalStartSearch::threshold() const {
  const double floor = ratio_ * static_cast<double>(best_);
  return capped_ ? std::max(floor, static_cast<double>(cap_score_)) : floor;
}

void GlobalStartSearch::capLeaves(std::size_t max_cells) {
  // Dropping below the max_cells-th best found so far is safe: the true max_cells-th best
  // is at least as high. Compacting once a quarter more has gathered keeps this linear.
  if (leaves_.size() < max_cells + std::max<std::size_t>(max_cells / 4, 1024)) return;
  std::nth_element(leaves_.begin(), leaves_.begin() + static_cast<std::ptrdiff_t>(max_cells - 1),
                   leaves_.end(),
                   [](const ScoredCell& a, const ScoredCell& b) { return a.score > b.score; });
  cap_score_ = leaves_[max_cells - 1].score;
  capped_ = true;
  std::erase_if(leaves_, [&](const ScoredCell& c) { return c.score < cap_score_; });
}

}  // namespace bioloc::posecell
