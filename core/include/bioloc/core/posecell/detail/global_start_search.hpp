#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/posecell/detail/pooled_likelihood.hpp"
#include "bioloc/core/posecell/observation_model.hpp"
#include "bioloc/core/posecell/pose_cell_geometry.hpp"

namespace bioloc::posecell {

/// @brief A free pose cell and its score (the sum over beams that the observation model
/// gives it).
struct ScoredCell {
  float score = 0.0f;
  int ix = 0;
  int iy = 0;
  int itheta = 0;
};

/// @brief What one coarse-to-fine search did.
struct GlobalStartStats {
  std::size_t free_cells = 0;  ///< free cells of the uniform belief (x, y and theta)
  std::size_t bounded = 0;     ///< blocks whose bound was computed (every level)
  std::size_t scored = 0;      ///< full-resolution cells scored exactly
  std::size_t kept = 0;        ///< cells kept
};

/// @brief Which cells of a uniform belief over the free cells deserve activity after the
/// first scan, found coarse to fine instead of by scoring every free cell.
///
/// Blocks of 2^k x 2^k cells of one theta layer (k = kDenseLevel .. kTopLevel) are bounded
/// by ObservationModel::blockBound() on max-pooled likelihood grids and expanded best bound
/// first, in batches scored in parallel; a block of kDenseLevel is expanded by scoring all
/// its cells (ObservationModel::blockScores(): a row of 8 cells per vector load), which costs
/// less than bounding the levels below it and scoring the survivors one by one (the batches
/// depend on bounds only, so the result is the same for any thread count). A cell is kept when its
/// exact score s (cellScore()) is positive and s >= max(ratio * s_best, s_N), s_N the max_cells-th
/// best score (0: no such limit); a block whose bound is below that threshold holds no kept cell,
/// so the kept set is exactly what scoring every free cell would keep. Of more than max_cells kept
/// cells (ties at s_N), the first in (score descending, theta, y, x) order stay.
class GlobalStartSearch {
 public:
  /// @brief Blocks of the coarsest level are 2^kTopLevel cells on a side.
  static constexpr int kTopLevel = 5;
  /// @brief Blocks of 2^kDenseLevel cells on a side (2 x 2 bricks' x-y footprints) are
  /// scored cell by cell rather than bounded further. On the campus's first scan (2.3 M
  /// cells kept) levels 3 and 4 cost the same within the noise and 5 more; 4 needs one
  /// pooled level fewer (docs/PERFORMANCE.md, "The bundled campus case").
  static constexpr int kDenseLevel = 4;

  GlobalStartSearch() = default;
  /// @brief Pools `grid` (the grid `model` reads) deep enough for the coarsest blocks.
  GlobalStartSearch(const LikelihoodGrid& grid, const ObservationModel& model,
                    const PoseCellGeometry& cells);

  /// @brief The free cells (posecell::freeCells() of the same network), once per start.
  void setFreeCells(const std::vector<std::uint8_t>& free);
  /// @brief Free (x, y) cells of the last setFreeCells().
  [[nodiscard]] std::size_t freeCellsXY() const { return free_xy_; }

  /// @brief Writes the kept cells of the uniform belief for `scan` to `kept` (in theta, y,
  /// x order). Returns false, leaving `kept` empty, when the scan has no usable beam.
  bool run(ObservationModel& model, const LaserScan& scan, std::size_t max_beams, double ratio,
           std::size_t max_cells, std::vector<ScoredCell>& kept);

  /// @brief Counts of the last run().
  [[nodiscard]] const GlobalStartStats& stats() const { return stats_; }

 private:
  struct Node {
    double bound = 0.0;  // bounds the score of every cell of the block
    std::uint32_t bx = 0;
    std::uint32_t by = 0;
    std::uint16_t itheta = 0;
    std::uint8_t level = 0;
  };
  struct Child {
    Node node;
    bool valid = false;
  };
  // A batch block of kDenseLevel, scored: its free cells, their best score, and those
  // that passed the threshold (dense_leaves_[first, first + kept)).
  struct DenseBlock {
    std::size_t first = 0;
    std::size_t kept = 0;
    std::size_t scored = 0;
    float best = 0.0f;
  };
  // Max-heap order: the larger bound first; ties go deeper first, then by position, so
  // that the order is total and the search the same on every run.
  static bool lowerPriority(const Node& a, const Node& b);
  [[nodiscard]] bool blockFree(int level, std::int64_t bx, std::int64_t by) const;
  [[nodiscard]] double boundOf(const ObservationModel& model, int level, std::uint32_t bx,
                               std::uint32_t by, int itheta) const;
  void seedTopLevel(const ObservationModel& model);
  void expandBatch(const ObservationModel& model);
  // Scores the cells of `block` (of kDenseLevel) into dense_leaves_ from `first`.
  void scoreDenseBlock(const ObservationModel& model, const Node& block, double t,
                       std::size_t first, DenseBlock& out);
  void mergeBatch();
  [[nodiscard]] double threshold() const;
  void capLeaves(std::size_t max_cells);

  PoseCellGeometry cells_;
  PooledLikelihood pooled_;
  int top_level_ = 0;
  std::vector<std::vector<std::uint8_t>> free_;  // per level: any free cell in the block
  std::vector<int> level_nx_;
  std::vector<int> level_ny_;
  std::size_t free_xy_ = 0;
  // Per run.
  double ratio_ = 0.0;
  double slack_ = 1.0;  // float rounding of a score, as a factor on the bound
  std::vector<Node> heap_;
  std::vector<std::uint64_t> top_sums_;  // the coarsest level's bounds, row by row
  std::vector<Node> batch_;
  std::vector<Child> children_;
  std::vector<DenseBlock> dense_;
  std::vector<ScoredCell> dense_leaves_;
  std::vector<ScoredCell> leaves_;
  float best_ = 0.0f;
  float cap_score_ = 0.0f;  // the max_cells-th best score once that many were found
  bool capped_ = false;
  GlobalStartStats stats_;
};

}  // namespace bioloc::posecell
