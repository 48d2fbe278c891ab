// Checks the promise that MclLocalizer::update() does not allocate after warm-up, by
// counting calls to the global operator new while updates run.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <numbers>

#include <tbb/global_control.h>

#include "bioloc/core/mcl/mcl_localizer.hpp"
#include "core/mcl/synthetic_world.hpp"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* countedAllocate(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1);
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}

}  // namespace

// Replacing the global allocation functions is how C++ lets a program observe them; the
// replacements only count and forward to malloc/free.
void* operator new(std::size_t size) { return countedAllocate(size); }
void* operator new[](std::size_t size) { return countedAllocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace bioloc {
namespace {

TEST(MclAllocation, TheCounterSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<double>(100, 1.0);
  g_counting = false;
  EXPECT_GE(g_allocations.load(), 2);  // the vector object and its buffer
  delete v;
}

TEST(MclAllocation, UpdateDoesNotAllocateAfterWarmUp) {
  const mcl_test::SyntheticWorld& world = mcl_test::asymmetricRoom();
  MclParams params = mclPreset("augmented");  // recovery draws take part too
  params.max_particles = 5000;
  // The second pass replays the drive from its fourth scan, a kidnap for the filter; a
  // relocalization records its reason (a string), which is no part of the steady state.
  params.relocalize_drop = 0.0;

  MclLocalizer mcl(world.field, world.free_mask, params);
  mcl.initializeGlobal();

  std::vector<LaserScan> scans;
  std::vector<Pose2D> motions;
  Pose2D robot{0.8, 2.5, 0.0};
  for (int k = 0; k < 12; ++k) {
    const Pose2D motion{0.2, 0.0, 0.05};
    robot = compose(robot, motion);
    motions.push_back(motion);
    scans.push_back(mcl_test::castScan(world, robot, 181, 1.5 * std::numbers::pi, 10.0));
  }
  for (int k = 0; k < 3; ++k) {  // warm-up: the first scan sizes the beam buffers
    mcl.update(motions[k], scans[k]);
    (void)mcl.estimate();
  }
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads));
    g_allocations = 0;
    g_counting = true;
    for (int k = 3; k < 12; ++k) {
      mcl.update(motions[k], scans[k]);
      (void)mcl.estimate();
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << threads << " thread(s)";
  }
}

}  // namespace
}  // namespace bioloc
