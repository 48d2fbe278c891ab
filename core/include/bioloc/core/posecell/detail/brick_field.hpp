#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "bioloc/core/detail/default_init_allocator.hpp"
#include "bioloc/core/posecell/pose_cell_geometry.hpp"

namespace bioloc::posecell {

/// @brief Edge of a brick in cells, along x, y and theta alike.
inline constexpr int kBrickEdge = 8;
/// @brief log2(kBrickEdge): cell index >> kBrickShift is the brick index.
inline constexpr int kBrickShift = 3;
/// @brief Cells per brick.
inline constexpr int kBrickCells = kBrickEdge * kBrickEdge * kBrickEdge;

/// @brief Offset of cell (lx, ly, lt) inside a brick: x fastest, theta slowest.
[[nodiscard]] constexpr int brickLocal(int lx, int ly, int lt) {
  return (lt * kBrickEdge + ly) * kBrickEdge + lx;
}

/// @brief Position of a brick in the brick lattice.
struct BrickCoord {
  int bx = 0;
  int by = 0;
  int btheta = 0;
};

/// @brief A box of local cell coordinates [lo, hi] per axis (x, y, theta) inside one brick
/// that holds every nonzero cell of the brick (it may hold zeros too). Passes compute only
/// the lines that can see a nonzero cell, which keeps the cost of a small packet close to
/// its size rather than to the 512 cells of each brick it touches.
struct BrickBox {
  std::int8_t lo[3] = {kBrickEdge, kBrickEdge, kBrickEdge};
  std::int8_t hi[3] = {-1, -1, -1};

  /// @brief Whether the box holds no cell.
  [[nodiscard]] bool empty() const { return lo[0] > hi[0]; }
  /// @brief Grows the box to hold cell (lx, ly, lt).
  void add(int lx, int ly, int lt) {
    const int c[3] = {lx, ly, lt};
    for (int a = 0; a < 3; ++a) {
      if (c[a] < lo[a]) lo[a] = static_cast<std::int8_t>(c[a]);
      if (c[a] > hi[a]) hi[a] = static_cast<std::int8_t>(c[a]);
    }
  }
  /// @brief Grows the box to hold another box.
  void add(const BrickBox& b) {
    for (int a = 0; a < 3; ++a) {
      if (b.lo[a] < lo[a]) lo[a] = b.lo[a];
      if (b.hi[a] > hi[a]) hi[a] = b.hi[a];
    }
  }
};

/// @brief Sparse pose-cell activity: dense 8x8x8 bricks of float, only where active.
///
/// Bricks are kept sorted by id (theta-brick major, then y, then x), so every pass and
/// reduction visits them in one fixed order whatever the thread count. The id -> brick
/// look-up is a flat table over the whole (bounded) brick lattice: a perfect hash that
/// costs one int per 512 cells. Cells outside the network (the tail of a partial edge
/// brick) always hold 0. Zero means inactive.
class BrickField {
 public:
  BrickField() = default;
  /// @brief An empty field over the given network.
  explicit BrickField(const PoseCellGeometry& geometry) { reset(geometry); }

  /// @brief Empty the field and (re)size it for a network.
  void reset(const PoseCellGeometry& geometry);
  /// @brief Remove every brick (keeps the memory for reuse).
  void clear();

  /// @brief The network this field covers.
  [[nodiscard]] const PoseCellGeometry& geometry() const { return geometry_; }
  /// @brief Bricks along x, y and theta.
  [[nodiscard]] int bricksX() const { return nbx_; }
  [[nodiscard]] int bricksY() const { return nby_; }
  [[nodiscard]] int bricksTheta() const { return nbt_; }
  /// @brief Number of possible brick ids.
  [[nodiscard]] std::size_t latticeSize() const { return directory_.size(); }
  /// @brief Id of a brick from its lattice coordinates (which must be valid).
  [[nodiscard]] std::uint32_t brickId(int bx, int by, int btheta) const {
    return static_cast<std::uint32_t>((btheta * nby_ + by) * nbx_ + bx);
  }
  /// @brief Lattice coordinates of a brick id.
  [[nodiscard]] BrickCoord brickCoord(std::uint32_t id) const {
    const int i = static_cast<int>(id);
    return {i % nbx_, (i / nbx_) % nby_, i / (nbx_ * nby_)};
  }

  /// @brief Number of bricks held.
  [[nodiscard]] std::size_t size() const { return ids_.size(); }
  /// @brief Whether no brick is held.
  [[nodiscard]] bool empty() const { return ids_.empty(); }
  /// @brief Id of the i-th brick (ascending in i).
  [[nodiscard]] std::uint32_t id(std::size_t i) const { return ids_[i]; }
  /// @brief The held ids, ascending.
  [[nodiscard]] std::span<const std::uint32_t> ids() const { return ids_; }
  /// @brief Cells of the i-th brick (kBrickCells floats, see brickLocal()).
  [[nodiscard]] float* data(std::size_t i) { return pool_.data() + slotOffset(i); }
  [[nodiscard]] const float* data(std::size_t i) const { return pool_.data() + slotOffset(i); }
  /// @brief Box holding every nonzero cell of the i-th brick. Whoever writes cells through
  /// data() must keep it a superset (shrinking values never breaks it).
  [[nodiscard]] BrickBox& box(std::size_t i) { return boxes_[i]; }
  [[nodiscard]] const BrickBox& box(std::size_t i) const { return boxes_[i]; }
  /// @brief Sets the i-th brick's box to the tight box of its nonzero cells.
  void recomputeBox(std::size_t i);
  /// @brief Position of a brick in the sorted list, or -1 when not held.
  [[nodiscard]] std::int32_t indexOf(std::uint32_t id) const { return directory_[id]; }
  /// @brief Cells of a brick by id, or nullptr when not held.
  [[nodiscard]] const float* find(std::uint32_t id) const {
    const std::int32_t i = directory_[id];
    return i < 0 ? nullptr : data(static_cast<std::size_t>(i));
  }

  /// @brief Replace the contents by bricks with these ids (ascending, unique). Their cells
  /// and boxes are left unspecified: the caller must write every cell and box.
  void assignSorted(std::span<const std::uint32_t> ids);
  /// @brief Keep brick i only where keep[i] != 0, preserving order.
  void compact(std::span<const std::uint8_t> keep);
  /// @brief Index of the brick, inserting a zero brick first when it is not held (linear
  /// in the number of bricks: for initialization and injection, not for passes).
  std::size_t ensureBrick(std::uint32_t id);

  /// @brief Activity of a cell (theta wraps; outside x/y bounds reads 0).
  [[nodiscard]] float value(int ix, int iy, int itheta) const;
  /// @brief Add to a cell's activity (theta wraps; outside x/y bounds is ignored).
  void addValue(int ix, int iy, int itheta, float v);

  /// @brief Number of nonzero cells.
  [[nodiscard]] std::size_t activeCellCount() const;
  /// @brief Sum of all activity, in a fixed order (same bits for any thread count).
  [[nodiscard]] double sum() const;
  /// @brief Largest activity (0 when empty).
  [[nodiscard]] float maxValue() const;

  /// @brief Calls f(ix, iy, itheta, value) for every nonzero cell, bricks in id order.
  template <typename F>
  void forEachActive(F&& f) const {
    for (std::size_t i = 0; i < ids_.size(); ++i) {
      const BrickCoord b = brickCoord(ids_[i]);
      const float* cells = data(i);
      for (int lt = 0; lt < kBrickEdge; ++lt) {
        for (int ly = 0; ly < kBrickEdge; ++ly) {
          for (int lx = 0; lx < kBrickEdge; ++lx) {
            const float v = cells[brickLocal(lx, ly, lt)];
            if (v != 0.0f) {
              f(b.bx * kBrickEdge + lx, b.by * kBrickEdge + ly, b.btheta * kBrickEdge + lt, v);
            }
          }
        }
      }
    }
  }

 private:
  [[nodiscard]] std::size_t slotOffset(std::size_t i) const {
    return static_cast<std::size_t>(slots_[i]) * kBrickCells;
  }

  PoseCellGeometry geometry_;
  int nbx_ = 0;
  int nby_ = 0;
  int nbt_ = 0;
  std::vector<std::int32_t> directory_;  // brick id -> list index, -1 when not held
  std::vector<std::uint32_t> ids_;       // ascending
  std::vector<std::uint32_t> slots_;     // list index -> brick slot in pool_
  std::vector<BrickBox> boxes_;          // list index -> box of its nonzero cells
  // slots * kBrickCells. Growing it leaves the new cells unwritten: assignSorted()'s
  // callers write every cell anyway, and a pass that doubles a packet's bricks would
  // otherwise zero them all first.
  std::vector<float, detail::DefaultInitAllocator<float>> pool_;
  std::uint32_t slot_count_ = 0;          // slots in use (some may be orphaned by compact)
  mutable std::vector<double> partials_;  // per-brick partial sums of sum()
};

}  // namespace bioloc::posecell
