// Resource bounds: the cap on active pose cells (the strongest are kept, the same for any
// thread count), MCL's particle bound, and the pose-cell parameters' validation of the cap.

#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/core/posecell/activity_init.hpp"
#include "robustness_support.hpp"

namespace bioloc::robustness {
namespace {

// A global start on the room after one observation: many cells with many distinct values.
void globalStartAndObserve(PoseCellNetwork& network) {
  const World& world = asymmetricRoom();
  network.initializeUniform(posecell::freeCells(network.geometry(), world.free_mask));
  network.integratePath({});
  network.observe(castScan(world.map, truePath(1).front(), 0.0));
  network.excite();
  network.inhibitGlobally();
  network.normalize();
}

// Unsharpened (gamma 1) so that a global start keeps most of its cells after a scan.
PoseCellParams broadParams(std::size_t max_active_cells) {
  PoseCellParams p = testPoseCellParams();
  p.observation_gamma = 1.0;
  p.max_active_cells = max_active_cells;
  return p;
}

std::vector<float> activeValues(const PoseCellNetwork& network) {
  std::vector<float> values;
  network.activity().forEachActive([&](int, int, int, float v) { values.push_back(v); });
  return values;
}

TEST(ActiveCellCap, KeepsTheStrongestCellsUnderTheCap) {
  const World& world = asymmetricRoom();
  PoseCellNetwork uncapped(world.field, broadParams(0));
  globalStartAndObserve(uncapped);
  uncapped.prune();
  const std::size_t total = uncapped.activeCellCount();
  ASSERT_GT(total, 50000u);

  for (const std::size_t cap : {std::size_t{8}, std::size_t{1000}, total / 3, total - 1}) {
    SCOPED_TRACE(cap);
    PoseCellNetwork capped(world.field, broadParams(cap));
    globalStartAndObserve(capped);
    capped.prune();
    const std::size_t kept = capped.activeCellCount();
    EXPECT_LE(kept, cap);
    EXPECT_GT(kept, 0u);
    // Exactly the cells of the uncapped field at or above the weakest kept value, with the
    // same values; the next weaker value would have broken the cap.
    const std::vector<float> kept_values = activeValues(capped);
    const float weakest_kept = *std::min_element(kept_values.begin(), kept_values.end());
    std::size_t at_least_weakest = 0;
    float strongest_dropped = 0.0f;
    for (const float v : activeValues(uncapped)) {
      if (v >= weakest_kept) {
        ++at_least_weakest;
      } else {
        strongest_dropped = std::max(strongest_dropped, v);
      }
    }
    EXPECT_EQ(at_least_weakest, kept);
    std::size_t at_least_dropped = 0;
    for (const float v : activeValues(uncapped)) at_least_dropped += v >= strongest_dropped ? 1 : 0;
    EXPECT_GT(at_least_dropped, cap);
    capped.activity().forEachActive([&](int ix, int iy, int it, float v) {
      ASSERT_EQ(v, uncapped.activity().value(ix, iy, it));
    });
  }
}

TEST(ActiveCellCap, SameCellsForAnyThreadCount) {
  const World& world = asymmetricRoom();
  const PoseCellParams params = broadParams(12345);
  std::vector<std::vector<float>> results;
  for (const int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    PoseCellNetwork network(world.field, params);
    globalStartAndObserve(network);
    network.prune();
    results.push_back(activeValues(network));
  }
  EXPECT_EQ(results[0], results[1]);
}

TEST(ActiveCellCap, CappedGlobalStartStillLocalizes) {
  // A cap of 5% of a global start: the network degrades to its strongest hypotheses and
  // still finds the robot on the drive.
  const World& world = asymmetricRoom();
  PoseCellParams params = testPoseCellParams();
  PoseCellLocalizer probe(world.field, world.field, world.free_mask, params);
  params.max_active_cells = probe.freeCellCount() * 72 / 20;
  PoseCellLocalizer localizer(world.field, world.field, world.free_mask, params);
  localizer.initializeGlobal();
  const std::vector<Pose2D> path = truePath(30);
  for (std::size_t k = 0; k < path.size(); ++k) {
    localizer.update(k == 0 ? Pose2D{} : between(path[k - 1], path[k]),
                     castScan(world.map, path[k], 0.1 * static_cast<double>(k)));
    ASSERT_LE(localizer.activeCellCount(), params.max_active_cells) << "scan " << k;
    ASSERT_TRUE(isUsable(localizer.estimate())) << "scan " << k;
  }
  EXPECT_LT(distance(localizer.estimate().pose, path.back()), 0.3);
}

TEST(ActiveCellCap, ValidationRejectsACapBelowOneInjection) {
  PoseCellParams params;
  params.max_active_cells = 7;
  EXPECT_THROW(validate(params), ConfigError);
  params.max_active_cells = 0;  // no cap
  EXPECT_NO_THROW(validate(params));
  params.max_active_cells = 8;
  EXPECT_NO_THROW(validate(params));
}

TEST(ParticleBound, HugeParticleCountIsAClearErrorBeforeAllocating) {
  const World& world = asymmetricRoom();
  MclParams params = testMclParams();
  params.max_particles = kMaxParticles + 1;
  EXPECT_THROW(MclLocalizer(world.field, world.free_mask, params), ConfigError);
  params.max_particles = std::size_t{1} << 62;  // would be a std::length_error or bad_alloc
  EXPECT_THROW(MclLocalizer(world.field, world.free_mask, params), ConfigError);
  params.max_particles = kMaxParticles;
  EXPECT_NO_THROW(validateMclParams(params));
}

}  // namespace
}  // namespace bioloc::robustness
