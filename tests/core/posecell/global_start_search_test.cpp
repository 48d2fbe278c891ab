// The coarse-to-fine global start: the pooled grids bound the grid, the block bounds bound
// the observation model, and the search keeps exactly the cells that scoring every free
// cell keeps, for any thread count, on random worlds.

#include "bioloc/core/posecell/detail/global_start_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "bioloc/core/likelihood_grid_builder.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/core/posecell/activity_init.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "bioloc/core/posecell/pose_cell_network.hpp"

namespace bioloc::posecell {
namespace {

struct RandomWorld {
  OccupancyGrid map;
  LikelihoodGrid field;
  Grid2D<std::uint8_t> free;
  LaserScan scan;
  Pose2D truth;
};

void fill(OccupancyGrid& map, int x0, int y0, int x1, int y1) {
  const GridGeometry& g = map.geometry();
  for (int y = std::max(0, y0); y < std::min(g.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(g.width, x1); ++x) {
      map.set(x, y, Occupancy::Occupied);
    }
  }
}

// A ray-marched scan on the occupancy; rays that leave the map or reach range_max are
// invalid (infinite), so some beams of a pose near the border are missing.
LaserScan castScan(const OccupancyGrid& map, const Pose2D& pose, int beams, double noise,
                   std::mt19937& rng) {
  LaserScan scan;
  scan.angle_min = -3.0;
  scan.angle_increment = 6.0 / beams;
  scan.range_min = 0.05;
  scan.range_max = 8.0;
  std::normal_distribution<double> gauss(0.0, noise);
  const GridGeometry& g = map.geometry();
  for (int i = 0; i < beams; ++i) {
    const double a = pose.theta + scan.angle(static_cast<std::size_t>(i));
    float range = std::numeric_limits<float>::infinity();
    for (double r = 0.0; r < scan.range_max; r += 0.01) {
      const CellIndex c = g.worldToCell(pose.x + r * std::cos(a), pose.y + r * std::sin(a));
      if (!g.contains(c)) break;
      if (map.at(c.ix, c.iy) == Occupancy::Occupied) {
        range = static_cast<float>(r + gauss(rng));
        break;
      }
    }
    scan.ranges.push_back(range);
  }
  return scan;
}

// Random boxes and walls in a walled rectangle; a random free true pose and its scan.
// `outside` > 0 scores endpoints off the map (as the likelihood field does, tiny there).
RandomWorld makeWorld(unsigned seed, double resolution, float outside) {
  std::mt19937 rng(seed);
  GridGeometry g;
  g.resolution = resolution;
  g.origin_x = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
  g.origin_y = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
  g.width = static_cast<int>(
      std::lround(std::uniform_real_distribution<double>(4.0, 7.0)(rng) / resolution));
  g.height = static_cast<int>(
      std::lround(std::uniform_real_distribution<double>(3.0, 5.0)(rng) / resolution));
  RandomWorld w{OccupancyGrid(g, Occupancy::Free), {}, {}, {}, {}};
  const int t = 2;
  fill(w.map, 0, 0, g.width, t);
  fill(w.map, 0, g.height - t, g.width, g.height);
  fill(w.map, 0, 0, t, g.height);
  // One gap in the east wall lets beams leave the map.
  fill(w.map, g.width - t, 0, g.width, g.height / 3);
  fill(w.map, g.width - t, g.height / 2, g.width, g.height);
  std::uniform_int_distribution<int> px(0, g.width - 1);
  std::uniform_int_distribution<int> py(0, g.height - 1);
  std::uniform_int_distribution<int> size(2, 14);
  const int boxes = std::uniform_int_distribution<int>(3, 7)(rng);
  for (int k = 0; k < boxes; ++k) {
    const int x = px(rng);
    const int y = py(rng);
    fill(w.map, x, y, x + size(rng), y + size(rng));
  }
  const int walls = std::uniform_int_distribution<int>(1, 3)(rng);
  for (int k = 0; k < walls; ++k) {
    const int x = px(rng);
    const int y = py(rng);
    if (k % 2 == 0) {
      fill(w.map, x, y, x + 4 * size(rng), y + 2);
    } else {
      fill(w.map, x, y, x + 2, y + 4 * size(rng));
    }
  }
  w.field = buildLikelihoodField(w.map, LikelihoodFieldParams{0.1, 1.0});
  w.field.outside_value = outside;
  w.free = w.map.freeMask();
  std::uniform_real_distribution<double> ux(g.origin_x + 0.3, g.origin_x + g.sizeX() - 0.3);
  std::uniform_real_distribution<double> uy(g.origin_y + 0.3, g.origin_y + g.sizeY() - 0.3);
  std::uniform_real_distribution<double> ut(-3.14, 3.14);
  do {
    w.truth = {ux(rng), uy(rng), ut(rng)};
  } while (w.map.at(g.worldToCell(w.truth.x, w.truth.y).ix,
                    g.worldToCell(w.truth.x, w.truth.y).iy) != Occupancy::Free);
  w.scan = castScan(w.map, w.truth, 180, 0.01, rng);
  return w;
}

struct Exhaustive {
  std::vector<ScoredCell> free_cells;  // every free cell with its score
  float best = 0.0f;
};

Exhaustive scoreEverything(const ObservationModel& model, const PoseCellGeometry& g,
                           const std::vector<std::uint8_t>& free) {
  Exhaustive e;
  for (int t = 0; t < g.ntheta; ++t) {
    for (int iy = 0; iy < g.ny; ++iy) {
      for (int ix = 0; ix < g.nx; ++ix) {
        if (free[static_cast<std::size_t>(iy) * g.nx + ix] == 0) continue;
        const float s = model.cellScore(ix, iy, t);
        e.free_cells.push_back({s, ix, iy, t});
        e.best = std::max(e.best, s);
      }
    }
  }
  return e;
}

// What the search promises: positive scores at or above max(ratio * best, N-th best), the
// first max_cells of them in (score descending, theta, y, x) order, listed theta, y, x.
std::vector<ScoredCell> expectedKept(const Exhaustive& e, double ratio, std::size_t max_cells) {
  std::vector<ScoredCell> sorted = e.free_cells;
  std::sort(sorted.begin(), sorted.end(), [](const ScoredCell& a, const ScoredCell& b) {
    return std::tie(b.score, a.itheta, a.iy, a.ix) < std::tie(a.score, b.itheta, b.iy, b.ix);
  });
  double t = ratio * static_cast<double>(e.best);
  if (max_cells != 0 && sorted.size() >= max_cells) {
    t = std::max(t, static_cast<double>(sorted[max_cells - 1].score));
  }
  std::vector<ScoredCell> kept;
  for (const ScoredCell& c : sorted) {
    if (c.score > 0.0f && static_cast<double>(c.score) >= t) kept.push_back(c);
  }
  if (max_cells != 0 && kept.size() > max_cells) kept.resize(max_cells);
  std::sort(kept.begin(), kept.end(), [](const ScoredCell& a, const ScoredCell& b) {
    return std::tie(a.itheta, a.iy, a.ix) < std::tie(b.itheta, b.iy, b.ix);
  });
  return kept;
}

std::vector<std::tuple<int, int, int, float>> asTuples(const std::vector<ScoredCell>& cells) {
  std::vector<std::tuple<int, int, int, float>> out;
  for (const ScoredCell& c : cells) out.emplace_back(c.ix, c.iy, c.itheta, c.score);
  return out;
}

// Default parameters, but every global start searches (the random worlds are small).
PoseCellParams searchingParams() {
  PoseCellParams p;
  p.global_start_search_above = 0;
  return p;
}

PoseCellGeometry networkOf(const RandomWorld& w) {
  const PoseCellParams p;
  return PoseCellGeometry::covering(w.field.geometry(), p.cell_size_xy, p.cell_size_theta);
}

TEST(PooledLikelihood, BoundsEveryWindowAndIsTightInside) {
  std::mt19937 rng(3);
  LikelihoodGrid grid;
  GridGeometry g;
  g.resolution = 0.05;
  g.width = 37;
  g.height = 29;
  grid.values = Grid2D<float>(g, 0.0f);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  for (float& v : grid.values.cells) v = value(rng) * value(rng);
  grid.outside_value = 0.2f;
  const PooledLikelihood pooled(grid, 1, 5);
  std::uniform_int_distribution<int> corner(-40, 45);
  for (int trial = 0; trial < 4000; ++trial) {
    const int h = 1 + trial % 5;
    const int x0 = corner(rng);
    const int y0 = corner(rng);
    const int s = 1 << h;
    float exact = 0.0f;
    bool off_grid = false;
    for (int y = y0; y < y0 + s; ++y) {
      for (int x = x0; x < x0 + s; ++x) {
        const bool on = x >= 0 && y >= 0 && x < g.width && y < g.height;
        off_grid |= !on;
        exact = std::max(exact, on ? grid.values.at(x, y) : grid.outside_value);
      }
    }
    const std::uint32_t q = pooled.bound(x0, y0, h);
    ASSERT_GE(q * pooled.quantum(), static_cast<double>(exact)) << x0 << "," << y0 << " h" << h;
    if (!off_grid) {
      EXPECT_EQ(q, pooled.quantize(exact)) << "a window on the grid is bounded tightly";
    }
  }
}

class GlobalStartOnRandomWorlds : public ::testing::TestWithParam<double> {};

TEST_P(GlobalStartOnRandomWorlds, BlockBoundsBoundEveryCellOfTheirBlock) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const RandomWorld w = makeWorld(seed, GetParam(), seed % 2 == 0 ? 0.25f : 0.0f);
    const PoseCellGeometry g = networkOf(w);
    ObservationModel model(shareGrid(w.field), g);
    const PooledLikelihood pooled(w.field, std::max(1, ceilLog2(model.readSpan(2))),
                                  std::max(1, ceilLog2(model.readSpan(32))));
    ASSERT_GT(model.prepareAllLayers(w.scan, 90), 0u);
    std::mt19937 rng(seed);
    for (int trial = 0; trial < 300; ++trial) {
      const int level = 1 + trial % 5;
      const int side = 1 << level;
      const int bx = std::uniform_int_distribution<int>(0, (g.nx - 1) / side)(rng);
      const int by = std::uniform_int_distribution<int>(0, (g.ny - 1) / side)(rng);
      const int t = std::uniform_int_distribution<int>(0, g.ntheta - 1)(rng);
      const int ix0 = bx * side;
      const int iy0 = by * side;
      const int ix1 = std::min(g.nx - 1, ix0 + side - 1);
      const int iy1 = std::min(g.ny - 1, iy0 + side - 1);
      float best = 0.0f;
      for (int iy = iy0; iy <= iy1; ++iy) {
        for (int ix = ix0; ix <= ix1; ++ix) best = std::max(best, model.cellScore(ix, iy, t));
      }
      const double bound =
          static_cast<double>(model.blockBound(pooled, ix0, iy0, ix1, iy1, t)) * pooled.quantum();
      ASSERT_GE(bound, static_cast<double>(best)) << "seed " << seed << " level " << level;
    }
  }
}

TEST_P(GlobalStartOnRandomWorlds, BlockScoresAreTheCellScoresBitForBit) {
  // Every 8 x 8 block of the network (those at its edges hold cells off it, scored 0), rows
  // through the padded copy where the block's reads stay in it and cell by cell elsewhere.
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const RandomWorld w = makeWorld(seed, GetParam(), seed % 2 == 0 ? 0.25f : 0.0f);
    const PoseCellGeometry g = networkOf(w);
    ObservationModel model(shareGrid(w.field), g);
    ASSERT_GT(model.prepareAllLayers(w.scan, 90), 0u);
    std::vector<float> scores(static_cast<std::size_t>(kBrickEdge * kBrickEdge));
    for (int t = 0; t < g.ntheta; t += 7) {
      for (int iy0 = 0; iy0 < g.ny; iy0 += kBrickEdge) {
        for (int ix0 = 0; ix0 < g.nx; ix0 += kBrickEdge) {
          model.blockScores(ix0, iy0, t, scores.data());
          for (int ly = 0; ly < kBrickEdge; ++ly) {
            for (int lx = 0; lx < kBrickEdge; ++lx) {
              const int ix = ix0 + lx;
              const int iy = iy0 + ly;
              const float expected = ix < g.nx && iy < g.ny ? model.cellScore(ix, iy, t) : 0.0f;
              ASSERT_EQ(scores[static_cast<std::size_t>(ly * kBrickEdge + lx)], expected)
                  << "seed " << seed << " cell " << ix << "," << iy << "," << t;
            }
          }
        }
      }
    }
  }
}

TEST_P(GlobalStartOnRandomWorlds, KeepsExactlyWhatScoringEveryFreeCellKeeps) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const RandomWorld w = makeWorld(seed, GetParam(), seed % 3 == 0 ? 0.3f : 1e-20f);
    const PoseCellGeometry g = networkOf(w);
    ObservationModel model(shareGrid(w.field), g);
    GlobalStartSearch search(w.field, model, g);
    const std::vector<std::uint8_t> free = freeCells(g, w.free);
    search.setFreeCells(free);
    ASSERT_GT(model.prepareAllLayers(w.scan, 90), 0u);
    const Exhaustive all = scoreEverything(model, g, free);
    ASSERT_GT(all.best, 0.0f);
    for (const auto& [ratio, max_cells] : std::vector<std::pair<double, std::size_t>>{
             {0.25, 0}, {0.6, 0}, {0.9, 0}, {0.25, 50}, {0.0, 500}, {0.5, 1}}) {
      std::vector<ScoredCell> kept;
      ASSERT_TRUE(search.run(model, w.scan, 90, ratio, max_cells, kept));
      const std::vector<ScoredCell> expected = expectedKept(all, ratio, max_cells);
      ASSERT_FALSE(expected.empty());
      EXPECT_EQ(asTuples(kept), asTuples(expected))
          << "seed " << seed << " ratio " << ratio << " max " << max_cells;
      // The exhaustive best cell is among them.
      EXPECT_TRUE(std::any_of(kept.begin(), kept.end(),
                              [&](const ScoredCell& c) { return c.score == all.best; }));
      // These worlds are 3 x 3 blocks of 16 x 16 cells per layer, and a block whose bound
      // passes is scored whole: only a threshold close to the best rules blocks out.
      const bool distinctive = ratio >= 0.9;
      if (distinctive && max_cells == 0) {
        EXPECT_LT(search.stats().scored, all.free_cells.size())
            << "seed " << seed << " ratio " << ratio << ": the search scored every free cell";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(IntegerAndGeneralReads, GlobalStartOnRandomWorlds,
                         ::testing::Values(0.05, 0.04));

TEST(GlobalStartSearch, SameCellsForOneAndTwoThreads) {
  const RandomWorld w = makeWorld(11, 0.05, 0.0f);
  const PoseCellGeometry g = networkOf(w);
  const std::vector<std::uint8_t> free = freeCells(g, w.free);
  const auto run = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads));
    ObservationModel model(shareGrid(w.field), g);
    GlobalStartSearch search(w.field, model, g);
    search.setFreeCells(free);
    std::vector<ScoredCell> kept;
    EXPECT_TRUE(search.run(model, w.scan, 90, 0.25, 2000, kept));
    return std::make_pair(asTuples(kept), search.stats().bounded);
  };
  const auto one = run(1);
  const auto two = run(2);
  ASSERT_FALSE(one.first.empty());
  EXPECT_EQ(one.first, two.first);
  EXPECT_EQ(one.second, two.second);
}

// The network's global start: the kept cells carry the bits a full start gives them, and
// every cell left out is below the floor.
TEST(GlobalStartSearch, NetworkSeedsTheValuesOfAFullStart) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const RandomWorld w = makeWorld(seed, 0.05, 0.0f);
    PoseCellParams full_params;
    full_params.global_start_floor = 0.0;
    const PoseCellParams fast_params = searchingParams();
    PoseCellNetwork full(w.field, full_params);
    PoseCellNetwork fast(w.field, fast_params);
    const std::vector<std::uint8_t> free = freeCells(full.geometry(), w.free);
    const std::size_t count = full.startGlobal(free);
    EXPECT_EQ(fast.startGlobal(free), count);
    EXPECT_FALSE(full.globalStartPending());
    EXPECT_TRUE(fast.globalStartPending());
    EXPECT_EQ(fast.activeCellCount(), count);
    full.observe(w.scan);
    fast.observe(w.scan);
    EXPECT_FALSE(fast.globalStartPending());
    ASSERT_FALSE(fast.empty());
    EXPECT_LT(fast.activeCellCount(), full.activeCellCount() / 4) << "seed " << seed;
    fast.activity().forEachActive([&](int ix, int iy, int it, float v) {
      ASSERT_EQ(v, full.activity().value(ix, iy, it)) << ix << "," << iy << "," << it;
    });
    const float top = full.activity().maxValue();
    EXPECT_EQ(fast.activity().maxValue(), top);
    const auto floor = static_cast<float>(fast_params.global_start_floor * 1.001);
    full.activity().forEachActive([&](int ix, int iy, int it, float v) {
      if (fast.activity().value(ix, iy, it) == 0.0f) {
        ASSERT_LT(v, floor * top);
      }
    });
  }
}

TEST(GlobalStartSearch, AScanWithoutBeamsLeavesTheStartPending) {
  const RandomWorld w = makeWorld(5, 0.05, 0.0f);
  PoseCellNetwork net(w.field, searchingParams());
  net.startGlobal(freeCells(net.geometry(), w.free));
  LaserScan none = w.scan;
  std::fill(none.ranges.begin(), none.ranges.end(), std::numeric_limits<float>::infinity());
  net.step({0.1, 0.0, 0.0}, &none);
  EXPECT_TRUE(net.globalStartPending());
  EXPECT_FALSE(net.empty());
  net.step({0.0, 0.0, 0.0}, &w.scan);
  EXPECT_FALSE(net.globalStartPending());
  EXPECT_FALSE(net.empty());
}

TEST(GlobalStartSearch, AnInjectionBeforeTheFirstScanIsKept) {
  const RandomWorld w = makeWorld(7, 0.05, 0.0f);
  PoseCellNetwork net(w.field, searchingParams());
  net.startGlobal(freeCells(net.geometry(), w.free));
  net.inject(w.truth, 0.5);
  const std::size_t injected = net.activity().activeCellCount();
  ASSERT_GT(injected, 0u);
  net.observe(w.scan);
  // The injected cells sit at the true pose, so they match the scan and stay active.
  const CellIndex3 c = net.geometry().cellOf(w.truth);
  EXPECT_GT(net.activity().value(c.ix, c.iy, c.itheta), 0.0f);
}

TEST(GlobalStartSearch, ASmallStartIsScoredDensely) {
  const RandomWorld w = makeWorld(8, 0.05, 0.0f);
  PoseCellParams p;
  PoseCellNetwork net(w.field, p);
  const std::vector<std::uint8_t> free = freeCells(net.geometry(), w.free);
  const std::size_t count = net.startGlobal(free);
  ASSERT_LE(count, p.global_start_search_above);
  EXPECT_FALSE(net.globalStartPending());
  EXPECT_EQ(net.activity().activeCellCount(), count);  // every free cell, held
  p.global_start_search_above = count - 1;
  PoseCellNetwork searching(w.field, p);
  EXPECT_EQ(searching.startGlobal(free), count);
  EXPECT_TRUE(searching.globalStartPending());
  EXPECT_EQ(searching.activity().activeCellCount(), 0u);  // implicit until the first scan
}

// A searching global start and a few full steps of the localizer: the same activity, bit
// for bit, on 1 and 2 threads.
TEST(GlobalStartSearch, LocalizerRunIsTheSameForOneAndTwoThreads) {
  const RandomWorld w = makeWorld(12, 0.05, 0.0f);
  const auto run = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads));
    PoseCellLocalizer loc(w.field, w.field, w.free, searchingParams());
    loc.initializeGlobal();
    std::mt19937 rng(9);
    Pose2D truth = w.truth;
    std::vector<float> cells;
    for (int i = 0; i < 4; ++i) {
      const Pose2D motion{0.05, 0.0, 0.02};
      truth = compose(truth, motion);
      loc.update(motion, castScan(w.map, truth, 180, 0.01, rng));
    }
    const BrickField& f = loc.network().activity();
    for (std::size_t i = 0; i < f.size(); ++i) {
      cells.push_back(static_cast<float>(f.id(i)));
      cells.insert(cells.end(), f.data(i), f.data(i) + kBrickCells);
    }
    return cells;
  };
  const std::vector<float> one = run(1);
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(one, run(2));
}

// searchPlaces (the pose cells' relocalization from the map): the search of a global start,
// run on a held belief without touching it, ranks the true pose first.
TEST(SearchPlaces, FindsTheTruePoseFirstAndLeavesTheBeliefAlone) {
  for (const std::uint32_t seed : {3u, 9u, 21u}) {
    const RandomWorld w = makeWorld(seed, 0.05, 0.0f);
    PoseCellNetwork net(w.field, searchingParams());
    const Pose2D elsewhere{w.truth.x + 1.0, w.truth.y, w.truth.theta};
    net.inject(elsewhere, 1.0);
    const std::size_t held = net.activity().activeCellCount();
    const std::vector<PoseCellNetwork::FittingPlace> places =
        net.searchPlaces(w.scan, freeCells(net.geometry(), w.free), 3, 0.5, 0.5);
    ASSERT_FALSE(places.empty()) << seed;
    EXPECT_LT(std::hypot(places.front().pose.x - w.truth.x, places.front().pose.y - w.truth.y),
              0.15)
        << seed;
    EXPECT_LT(std::abs(wrapAngle(places.front().pose.theta - w.truth.theta)), 0.1) << seed;
    for (std::size_t i = 1; i < places.size(); ++i) {
      EXPECT_LE(places[i].score, places[i - 1].score);
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_FALSE(samePlace(places[i].pose, places[j].pose, 0.5, 0.5)) << i << " " << j;
      }
    }
    EXPECT_EQ(net.activity().activeCellCount(), held);
  }
}

}  // namespace
}  // namespace bioloc::posecell
