#include "bioloc/core/posecell/detail/brick_field.hpp"

#include <algorithm>
#include <numeric>

#include "bioloc/core/posecell/detail/parallel_bricks.hpp"

namespace bioloc::posecell {

void BrickField::reset(const PoseCellGeometry& geometry) {
  geometry_ = geometry;
  nbx_ = (geometry.nx + kBrickEdge - 1) / kBrickEdge;
  nby_ = (geometry.ny + kBrickEdge - 1) / kBrickEdge;
  nbt_ = (geometry.ntheta + kBrickEdge - 1) / kBrickEdge;
  directory_.assign(static_cast<std::size_t>(nbx_) * nby_ * nbt_, -1);
  ids_.clear();
  slots_.clear();
  boxes_.clear();
  pool_.clear();
  slot_count_ = 0;
}

void BrickField::clear() {
  for (const std::uint32_t id : ids_) directory_[id] = -1;
  ids_.clear();
  slots_.clear();
  boxes_.clear();
  pool_.clear();
  slot_count_ = 0;
}

void BrickField::assignSorted(std::span<const std::uint32_t> ids) {
  for (const std::uint32_t id : ids_) directory_[id] = -1;
  ids_.assign(ids.begin(), ids.end());
  slots_.resize(ids_.size());
  boxes_.resize(ids_.size());
  std::iota(slots_.begin(), slots_.end(), 0U);
  slot_count_ = static_cast<std::uint32_t>(ids_.size());
  pool_.resize(static_cast<std::size_t>(slot_count_) * kBrickCells);
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    directory_[ids_[i]] = static_cast<std::int32_t>(i);
  }
}

void BrickField::compact(std::span<const std::uint8_t> keep) {
  std::size_t w = 0;
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    if (keep[i] != 0) {
      ids_[w] = ids_[i];
      slots_[w] = slots_[i];
      boxes_[w] = boxes_[i];
      directory_[ids_[w]] = static_cast<std::int32_t>(w);
      ++w;
    } else {
      directory_[ids_[i]] = -1;
    }
  }
  ids_.resize(w);
  slots_.resize(w);
  boxes_.resize(w);
}

void BrickField::recomputeBox(std::size_t i) {
  BrickBox b;
  const float* cells = data(i);
  for (int lt = 0; lt < kBrickEdge; ++lt) {
    for (int ly = 0; ly < kBrickEdge; ++ly) {
      for (int lx = 0; lx < kBrickEdge; ++lx) {
        if (cells[brickLocal(lx, ly, lt)] != 0.0f) b.add(lx, ly, lt);
      }
    }
  }
  boxes_[i] = b;
}

std::size_t BrickField::ensureBrick(std::uint32_t id) {
  if (directory_[id] >= 0) return static_cast<std::size_t>(directory_[id]);
  const auto pos = std::lower_bound(ids_.begin(), ids_.end(), id);
  const auto index = static_cast<std::size_t>(pos - ids_.begin());
  ids_.insert(pos, id);
  slots_.insert(slots_.begin() + static_cast<std::ptrdiff_t>(index), slot_count_);
  boxes_.insert(boxes_.begin() + static_cast<std::ptrdiff_t>(index), BrickBox{});
  ++slot_count_;
  pool_.resize(static_cast<std::size_t>(slot_count_) * kBrickCells, 0.0f);
  std::fill_n(pool_.begin() + static_cast<std::ptrdiff_t>(slotOffset(index)), kBrickCells, 0.0f);
  for (std::size_t i = index; i < ids_.size(); ++i) {
    directory_[ids_[i]] = static_cast<std::int32_t>(i);
  }
  return index;
}

float BrickField::value(int ix, int iy, int itheta) const {
  if (!geometry_.containsXY(ix, iy)) return 0.0f;
  const int it = geometry_.wrapTheta(itheta);
  const float* cells = find(brickId(ix >> kBrickShift, iy >> kBrickShift, it >> kBrickShift));
  if (cells == nullptr) return 0.0f;
  constexpr int kMask = kBrickEdge - 1;
  return cells[brickLocal(ix & kMask, iy & kMask, it & kMask)];
}

void BrickField::addValue(int ix, int iy, int itheta, float v) {
  if (!geometry_.containsXY(ix, iy)) return;
  const int it = geometry_.wrapTheta(itheta);
  const std::size_t i =
      ensureBrick(brickId(ix >> kBrickShift, iy >> kBrickShift, it >> kBrickShift));
  constexpr int kMask = kBrickEdge - 1;
  data(i)[brickLocal(ix & kMask, iy & kMask, it & kMask)] += v;
  boxes_[i].add(ix & kMask, iy & kMask, it & kMask);
}

std::size_t BrickField::activeCellCount() const {
  auto count = [&](std::size_t begin, std::size_t end) {
    std::size_t n = 0;
    for (std::size_t i = begin; i != end; ++i) {
      const float* c = data(i);
      for (int k = 0; k < kBrickCells; ++k) n += c[k] != 0.0f ? 1 : 0;
    }
    return n;
  };
  if (ids_.size() <= kSerialBricks) return count(0, ids_.size());
  // Integer counts: any join order gives the same total.
  return parallelReduce(ids_.size(), 1, std::size_t{0}, count,
                        [](std::size_t a, std::size_t b) { return a + b; });
}

double BrickField::sum() const {
  // Per-brick partials in parallel, then a serial sum in brick order: the same bits for
  // any thread count (a parallel_reduce would split differently).
  partials_.resize(ids_.size());
  forBricks(ids_.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) {
      // Cells outside the box are 0, and adding +0 leaves a partial unchanged: the box
      // rows in ascending order give the bits of the whole brick.
      const float* c = data(i);
      const BrickBox& b = boxes_[i];
      double s = 0.0;
      for (int lt = b.lo[2]; lt <= b.hi[2]; ++lt) {
        for (int ly = b.lo[1]; ly <= b.hi[1]; ++ly) {
          const float* row = c + brickLocal(0, ly, lt);
          for (int lx = 0; lx < kBrickEdge; ++lx) s += row[lx];
        }
      }
      partials_[i] = s;
    }
  });
  double total = 0.0;
  for (const double s : partials_) total += s;
  return total;
}

float BrickField::maxValue() const {
  // Over the box rows only (the rest is 0, and the maximum starts at 0), 8 lanes at a
  // time: max is exact, so the lane order does not change the result.
  auto largest = [&](std::size_t begin, std::size_t end) {
    float lanes[kBrickEdge] = {};
    for (std::size_t i = begin; i != end; ++i) {
      const float* c = data(i);
      const BrickBox& b = boxes_[i];
      for (int lt = b.lo[2]; lt <= b.hi[2]; ++lt) {
        for (int ly = b.lo[1]; ly <= b.hi[1]; ++ly) {
          const float* row = c + brickLocal(0, ly, lt);
          for (int lx = 0; lx < kBrickEdge; ++lx)
            lanes[lx] = lanes[lx] < row[lx] ? row[lx] : lanes[lx];
        }
      }
    }
    float m = 0.0f;
    for (const float v : lanes) m = std::max(m, v);
    return m;
  };
  if (ids_.size() <= kSerialBricks) return largest(0, ids_.size());
  // max is exact and associative, so the split does not change the result.
  return parallelReduce(ids_.size(), 1, 0.0f, largest,
                        [](float a, float b) { return std::max(a, b); });
}

}  // namespace bioloc::posecell
