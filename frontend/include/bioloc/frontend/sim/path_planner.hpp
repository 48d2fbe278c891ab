#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "bioloc/core/grid.hpp"
#include "bioloc/frontend/sim/geometry2d.hpp"
#include "bioloc/frontend/sim/sim_random.hpp"
#include "bioloc/frontend/sim/world.hpp"

namespace bioloc::sim {

/// @brief Settings of the simulator's route planner.
struct PlannerParams {
  double step = 0.1;                 ///< metres between planning nodes
  double min_clearance = 0.4;        ///< metres from any wall for a node to be usable
  double preferred_clearance = 0.7;  ///< metres; closer to walls costs extra
  double clearance_weight = 3.0;     ///< extra cost per metre at zero clearance (relative)
};

/// @brief Routes through a world's free space: A* over a grid of nodes that keep
/// min_clearance from every wall, with a cost that keeps routes near corridor centres.
///
/// Only nodes connected to the largest region of usable nodes count, so every pick below can
/// reach every other.
///
/// A world too large for kMaxPlannerNodes nodes at params.step (the campus) is planned at a
/// whole multiple of the step instead, and its min_clearance grows by half the extra
/// diagonal, so that a route between nodes keeps as much room as at the finer step.
class PathPlanner {
 public:
  /// @brief The most nodes the grid has before its step grows.
  static constexpr double kMaxPlannerNodes = 524288.0;

  /// @brief Builds the node grid of `world` (throws ConfigError if no node is usable).
  explicit PathPlanner(const World& world, const PlannerParams& params = {});

  /// @brief A uniformly chosen usable node centre.
  [[nodiscard]] Point2 randomPoint(SimRandom& rng) const;
  /// @brief A uniformly chosen usable node centre whose distance from `from` lies in
  /// [min_distance, max_distance], or nullopt if there is none.
  [[nodiscard]] std::optional<Point2> randomPointAtDistance(const Point2& from, double min_distance,
                                                            double max_distance,
                                                            SimRandom& rng) const;
  /// @brief The cheapest route of node centres from the usable node nearest `from` to the one
  /// nearest `to` (both ends included; one point when they coincide).
  [[nodiscard]] std::vector<Point2> plan(const Point2& from, const Point2& to) const;
  /// @brief Whether the node nearest p is usable and lies within one step of p.
  [[nodiscard]] bool isUsable(const Point2& p) const;
  /// @brief The node grid's placement.
  [[nodiscard]] const GridGeometry& geometry() const { return usable_.geometry; }
  /// @brief How many nodes are usable.
  [[nodiscard]] std::size_t usableCount() const { return usable_list_.size(); }
  /// @brief The settings in use: `params` with the step and clearance grown for a large world.
  [[nodiscard]] const PlannerParams& params() const { return params_; }

 private:
  [[nodiscard]] std::optional<CellIndex> nearestUsable(const Point2& p) const;
  [[nodiscard]] Point2 centre(int index) const;

  PlannerParams params_;
  Grid2D<std::uint8_t> usable_;
  Grid2D<float> cost_;            // per-metre traversal cost of each node
  std::vector<int> usable_list_;  // offsets of usable nodes, in raster order
};

}  // namespace bioloc::sim
