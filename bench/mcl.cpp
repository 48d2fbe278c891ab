// Throughput of the MCL baseline's stages on a synthetic 20 m × 20 m room at 0.05 m with
// 60 beams, for 500 to 100000 particles. Stages run in parallel, so times are wall-clock.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "bioloc/core/grid.hpp"
#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/mcl/mcl_localizer.hpp"

namespace {

using bioloc::Pose2D;

struct Segment {
  double x0, y0, x1, y1;
};

double distanceToSegment(double px, double py, const Segment& s) {
  const double dx = s.x1 - s.x0;
  const double dy = s.y1 - s.y0;
  const double t =
      std::clamp(((px - s.x0) * dx + (py - s.y0) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(px - (s.x0 + t * dx), py - (s.y0 + t * dy));
}

// Ray–segment intersection distance, or infinity.
double rayHit(double ox, double oy, double c, double s, const Segment& seg) {
  const double ex = seg.x1 - seg.x0;
  const double ey = seg.y1 - seg.y0;
  const double denom = c * ey - s * ex;
  if (std::abs(denom) < 1e-12) {
    return std::numeric_limits<double>::infinity();
  }
  const double wx = seg.x0 - ox;
  const double wy = seg.y0 - oy;
  const double t = (wx * ey - wy * ex) / denom;
  const double u = (wx * s - wy * c) / denom;
  return t > 0.0 && u >= 0.0 && u <= 1.0 ? t : std::numeric_limits<double>::infinity();
}

// Walls of the room: the outline plus a few interior walls, so the field is not trivial.
std::vector<Segment> roomWalls() {
  return {{0, 0, 20, 0},  {20, 0, 20, 20}, {20, 20, 0, 20},  {0, 20, 0, 0},   {5, 0, 5, 8},
          {5, 12, 5, 20}, {10, 5, 16, 5},  {14, 10, 14, 20}, {8, 14, 12, 14}, {16, 15, 20, 15}};
}

struct World {
  bioloc::LikelihoodGrid field;
  bioloc::Grid2D<std::uint8_t> free_mask;
  bioloc::LaserScan scan;
  Pose2D truth{2.5, 10.0, 0.3};
};

const World& world() {
  static const World w = [] {
    constexpr double kSigma = 0.2;
    constexpr double kMaxDist = 2.0;
    bioloc::GridGeometry g;
    g.resolution = 0.05;
    g.width = 400;
    g.height = 400;
    World out;
    out.field.values = bioloc::Grid2D<float>(g, 0.0f);
    out.free_mask = bioloc::Grid2D<std::uint8_t>(g, 0);
    const auto value = [&](double d) {
      d = std::min(d, kMaxDist);
      return static_cast<float>(std::exp(-d * d / (2 * kSigma * kSigma)));
    };
    out.field.outside_value = value(kMaxDist);
    const auto walls = roomWalls();
    for (int iy = 0; iy < g.height; ++iy) {
      for (int ix = 0; ix < g.width; ++ix) {
        double d = std::numeric_limits<double>::infinity();
        for (const Segment& s : walls) {
          d = std::min(d, distanceToSegment(g.cellCenterX(ix), g.cellCenterY(iy), s));
        }
        out.field.values.at(ix, iy) = value(d);
        out.free_mask.at(ix, iy) = d > g.resolution ? 1 : 0;
      }
    }
    // 360 beams over 270°; the model keeps 60 of them, as nav2's max_beams.
    out.scan.angle_min = -0.75 * std::numbers::pi;
    out.scan.angle_increment = 1.5 * std::numbers::pi / 359.0;
    out.scan.range_min = 0.1;
    out.scan.range_max = 30.0;
    for (int i = 0; i < 360; ++i) {
      const double a = out.truth.theta + out.scan.angle(static_cast<std::size_t>(i));
      double r = std::numeric_limits<double>::infinity();
      for (const Segment& s : walls) {
        r = std::min(r, rayHit(out.truth.x, out.truth.y, std::cos(a), std::sin(a), s));
      }
      out.scan.ranges.push_back(static_cast<float>(std::min(r, out.scan.range_max)));
    }
    return out;
  }();
  return w;
}

// A filter of exactly n particles (min = max = n keeps the KLD size fixed) spread
// around the true pose, as in tracking after convergence.
bioloc::MclLocalizer makeFilter(std::size_t n) {
  bioloc::MclParams params;
  params.min_particles = n;
  params.max_particles = n;
  bioloc::MclLocalizer mcl(world().field, world().free_mask, params);
  mcl.initializeGaussian(world().truth, 0.5, 0.2);
  return mcl;
}

const Pose2D kMotion{0.1, 0.0, 0.02};

void mclMotion(benchmark::State& state) {
  auto mcl = makeFilter(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    mcl.predict(kMotion);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void mclSensor(benchmark::State& state) {
  auto mcl = makeFilter(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(mcl.weigh(world().scan));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void mclResample(benchmark::State& state) {
  auto mcl = makeFilter(static_cast<std::size_t>(state.range(0)));
  mcl.weigh(world().scan);
  for (auto _ : state) {
    mcl.resample();
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void mclEstimate(benchmark::State& state) {
  auto mcl = makeFilter(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    mcl.predict({});  // marks the estimate stale without moving anything
    benchmark::DoNotOptimize(mcl.estimate());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void mclFullUpdate(benchmark::State& state) {
  auto mcl = makeFilter(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    mcl.update(kMotion, world().scan);
    benchmark::DoNotOptimize(mcl.estimate());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void particleCounts(benchmark::internal::Benchmark* b) {
  for (int n : {500, 1000, 2000, 5000, 10000, 20000, 50000, 100000}) {
    b->Arg(n);
  }
  b->UseRealTime()->Unit(benchmark::kMicrosecond);
}

BENCHMARK(mclMotion)->Apply(particleCounts);
BENCHMARK(mclSensor)->Apply(particleCounts);
BENCHMARK(mclResample)->Apply(particleCounts);
BENCHMARK(mclEstimate)->Apply(particleCounts);
BENCHMARK(mclFullUpdate)->Apply(particleCounts);

}  // namespace

BENCHMARK_MAIN();
