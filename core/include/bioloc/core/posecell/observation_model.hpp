#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "bioloc/core/detail/default_init_allocator.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/posecell/detail/beam_endpoints.hpp"
#include "bioloc/core/posecell/detail/brick_field.hpp"
#include "bioloc/core/posecell/detail/pooled_likelihood.hpp"

namespace bioloc::posecell {

/// @brief Indices of the beams an update uses: the valid ones, evenly subsampled to at
/// most max_beams (0 = no limit). Beam k of m taken from n valid is valid[floor((k + 1/2)
/// n / m)]. Writes into `out` (reused, so no allocation once warm).
void selectBeams(const LaserScan& scan, std::size_t max_beams, std::vector<std::size_t>& out);

/// @brief What one observation update did.
struct ObservationOutcome {
  std::size_t beams = 0;        ///< beams used (0: the scan had none, activity unchanged)
  double max_likelihood = 0.0;  ///< largest p over the active cells (mean over beams)
  bool activity_died = false;   ///< no active cell matched at all (max p == 0)
};

/// @brief The observation update (eqs. 4-5) against a precomputed LikelihoodGrid.
///
/// For each active cell, p = mean over the used beams of the grid value at the beam
/// endpoint of (cell centre pose) + scan.sensor_offset + beam, then PC *= (p / max p)^gamma
/// with max p over the active cells (normalizing first, so the power cannot underflow
/// the whole network). Endpoint offsets are tabulated per active theta layer once per
/// scan, so one cell costs one grid read per beam. When k_xy is a whole multiple r of the
/// grid resolution (the usual case: 0.1 m cells, 0.05 m map) the offsets are integer
/// offsets into a copy of the grid padded with its outside value, exact and branch-free,
/// whose columns are grouped by residue mod r so that a row of 8 cells reads 8
/// consecutive floats per beam (one vector load);
/// otherwise each read computes its grid cell, with bounds checks. The grid's geometry
/// may differ from the cells': it is read by world position.
class ObservationModel {
 public:
  ObservationModel() = default;
  /// @brief A model reading `grid` (shared) for the given network.
  ObservationModel(SharedLikelihoodGrid grid, const PoseCellGeometry& cells);

  /// @brief Weighs `field` by the scan (see the class comment).
  ObservationOutcome apply(const LaserScan& scan, double gamma, std::size_t max_beams,
                           BrickField& field);

  /// @brief The grid read.
  [[nodiscard]] const LikelihoodGrid& grid() const { return *grid_; }
  /// @brief Whether reads use the padded integer-offset path.
  [[nodiscard]] bool usesIntegerOffsets() const { return ratio_ > 0; }

  /// @brief Prepares cellScore() and blockBound() on every theta layer for one scan (a
  /// global start scores the uniform belief); returns the number of beams used.
  std::size_t prepareAllLayers(const LaserScan& scan, std::size_t max_beams);
  /// @brief The sum over the prepared beams that apply() computes for cell (ix, iy,
  /// itheta): the same grid reads in the same order, hence the same bits.
  [[nodiscard]] float cellScore(int ix, int iy, int itheta) const;
  /// @brief cellScore() of the kBrickEdge x kBrickEdge cells from (ix0, iy0) at layer itheta
  /// (ix0 and iy0 multiples of kBrickEdge: one brick's x-y footprint) into
  /// scores[ly * kBrickEdge + lx], the same bits; a row is read as one vector load per beam
  /// where every read of the block stays inside the padded copy. Cells off the network get 0.
  void blockScores(int ix0, int iy0, int itheta, float* scores) const;
  /// @brief Quanta of `pooled` whose sum bounds, beam by beam, the cellScore() of every
  /// cell of [ix0, ix1] x [iy0, iy1] at layer itheta: each beam's reads over the block lie
  /// in one window of the grid, bounded by one look-up. A block wider than the pooled
  /// levels reach gets the largest possible bound (so it is never ruled out).
  [[nodiscard]] std::uint64_t blockBound(const PooledLikelihood& pooled, int ix0, int iy0, int ix1,
                                         int iy1, int itheta) const;
  /// @brief blockBound() of every block of 2^level x 2^level cells of row `by` at layer
  /// itheta (blocks bx = 0 .. blocks - 1, clipped at the network's edge) into sums[bx]; on
  /// the integer path beam by beam along the row (each beam's look-ups then walk the
  /// pooled level in order), bounding a clipped block by its full block's window.
  void rowOfBlockBounds(const PooledLikelihood& pooled, int level, int by, int blocks, int itheta,
                        std::uint64_t* sums) const;
  /// @brief The most grid cells, along x or y, that one beam's reads span over `cells`
  /// consecutive pose cells (the window the pooled levels must cover).
  [[nodiscard]] std::int64_t readSpan(int cells) const;

 private:
  void prepareScan(const LaserScan& scan, std::size_t max_beams);
  void ensurePadding(double reach_m);
  void copyPadded(int pad);
  [[nodiscard]] bool brickInsidePad(const BrickCoord& b) const;
  [[nodiscard]] float cellSumChecked(int ix, int iy, int itheta) const;
  void markLayers(const BrickField& field);
  void buildOffsets();
  float cellSum(int ix, int iy, int itheta) const;
  // Integer path: where cell (ix, iy)'s reads start (offsets_ are relative to it).
  [[nodiscard]] const float* rowBase(int ix, int iy) const {
    return padded_.data() + static_cast<std::ptrdiff_t>(iy * ratio_ + pad_) * padded_width_ + ix;
  }
  void rowSums(int ix0, int iy, int itheta, float* sums) const;

  SharedLikelihoodGrid grid_ = shareGrid({});
  PoseCellGeometry cells_;
  int ratio_ = 0;         // k_xy / resolution when whole (and origins agree), else 0
  int ratio_shift_ = -1;  // log2(ratio_) when ratio_ is a power of two, else -1
  // Integer path: the grid padded with its outside value, columns split by residue
  // modulo ratio_ (ratio_ planes of padded_width_ columns), so that the 8 cells of a row
  // read 8 consecutive floats per beam.
  std::vector<float, detail::DefaultInitAllocator<float>>
      padded_;  // every cell written by copyPadded
  int pad_ = -1;
  int max_pad_ = 0;                   // the pad of the largest copy the budget allows
  int padded_width_ = 0;              // columns per residue plane
  int padded_height_ = 0;             // rows
  std::ptrdiff_t residue_plane_ = 0;  // floats per residue plane
  // Per scan.
  std::vector<std::size_t> beams_;
  BeamEndpoints endpoints_;
  std::vector<double> end_x_;  // beam endpoints in the robot frame, metres
  std::vector<double> end_y_;
  std::vector<std::uint8_t> layer_needed_;
  std::vector<std::int32_t> offsets_;   // integer path: layer x beam
  std::vector<std::int32_t> offset_x_;  // integer path: layer x beam, grid cells from the centre
  std::vector<std::int32_t> offset_y_;
  /// Extremes of offset_x_ and offset_y_ over the needed layers (lo > hi: none).
  struct OffsetReach {
    std::int32_t lo_x = std::numeric_limits<std::int32_t>::max();
    std::int32_t hi_x = std::numeric_limits<std::int32_t>::min();
    std::int32_t lo_y = std::numeric_limits<std::int32_t>::max();
    std::int32_t hi_y = std::numeric_limits<std::int32_t>::min();
  };
  OffsetReach reach_;
  std::vector<double> grid_dx_;  // layer x beam, grid cells (the general path reads them)
  std::vector<double> grid_dy_;
  std::vector<double> layer_cos_;
  std::vector<double> layer_sin_;
  // Per update.
  std::vector<float> sums_;  // per active cell: sum over beams
  std::vector<float> brick_max_;
  std::vector<std::uint8_t> keep_;
};

}  // namespace bioloc::posecell
