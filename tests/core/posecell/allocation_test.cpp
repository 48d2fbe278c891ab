// Counts global operator new calls to show that a warmed-up update does not allocate.

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "bioloc/core/map_localizer.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "core/posecell/synthetic_world.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* countedAllocate(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return countedAllocate(n); }
void* operator new[](std::size_t n) { return countedAllocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace bioloc {
namespace {

constexpr Pose2D kDriveStart{1.5, 1.0, 0.2};

/// Eight steps back and forth along the same stretch of the L room, so that repeating them
/// repeats the regime: after a few rounds every buffer has its steady size.
struct Drive {
  std::vector<LaserScan> scans;
  std::vector<Pose2D> motions;
};

Drive backAndForth(const posecell::synthetic::SyntheticWorld& world) {
  std::mt19937 rng(9);
  Pose2D truth = kDriveStart;
  Drive d;
  for (int i = 0; i < 8; ++i) {
    const Pose2D m{i < 4 ? 0.1 : -0.1, 0.0, i < 4 ? 0.02 : -0.02};
    truth = compose(truth, m);
    d.motions.push_back(m);
    d.scans.push_back(posecell::synthetic::simulateScan(world, truth, 180, 0.01, rng));
  }
  return d;
}

TEST(HotPath, WarmedUpTrackingUpdatesDoNotAllocate) {
  // One thread: which TBB workers pick up tasks (and so warm their scratch) is otherwise
  // up to the scheduler.
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
  const posecell::synthetic::SyntheticWorld world = posecell::synthetic::makeLRoom(0.1);
  PoseCellLocalizer loc(world.field, world.field, world.free, PoseCellParams{});
  loc.initializeGaussian(kDriveStart, 0.1, 0.05);
  const Drive drive = backAndForth(world);
  for (int round = 0; round < 3; ++round) {
    for (std::size_t i = 0; i < drive.scans.size(); ++i) {
      loc.update(drive.motions[i], drive.scans[i]);
    }
  }
  // The counter itself works.
  g_allocations = 0;
  g_counting = true;
  auto* probe = new std::vector<int>(10);
  g_counting = false;
  delete probe;
  ASSERT_GE(g_allocations.load(), 2);

  g_allocations = 0;
  g_counting = true;
  for (std::size_t i = 0; i < drive.scans.size(); ++i) loc.update(drive.motions[i], drive.scans[i]);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(loc.reinitializations(), 0u);
}

// Through MapLocalizer, which adds the status, the fit and the covariance (poseCovariance)
// to each engine's update: still nothing allocated once warm, for either method.
class MapLocalizerAllocation : public testing::TestWithParam<LocalizationMethod> {};

TEST_P(MapLocalizerAllocation, WarmedUpTrackingUpdatesDoNotAllocate) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
  const posecell::synthetic::SyntheticWorld world = posecell::synthetic::makeLRoom(0.1);
  OccupancyGrid map(world.occupied.geometry);
  for (int iy = 0; iy < map.geometry().height; ++iy) {
    for (int ix = 0; ix < map.geometry().width; ++ix) {
      if (world.occupied.at(ix, iy) != 0) map.set(ix, iy, Occupancy::Occupied);
      if (world.free.at(ix, iy) != 0) map.set(ix, iy, Occupancy::Free);
    }
  }
  MapLocalizer loc(GetParam(), localizationPreset("default"), map);
  loc.initializeGaussian(kDriveStart, 0.1, 0.05);
  const Drive drive = backAndForth(world);
  for (int round = 0; round < 3; ++round) {
    for (std::size_t i = 0; i < drive.scans.size(); ++i) {
      (void)loc.update(drive.motions[i], drive.scans[i]);
    }
  }
  g_allocations = 0;
  g_counting = true;
  for (std::size_t i = 0; i < drive.scans.size(); ++i) {
    (void)loc.update(drive.motions[i], drive.scans[i]);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(loc.estimate().status, LocalizationStatus::Tracking);
}

INSTANTIATE_TEST_SUITE_P(BothMethods, MapLocalizerAllocation,
                         testing::Values(LocalizationMethod::PoseCell, LocalizationMethod::Mcl),
                         [](const testing::TestParamInfo<LocalizationMethod>& param_info) {
                           return std::string(methodName(param_info.param));
                         });

}  // namespace
}  // namespace bioloc
