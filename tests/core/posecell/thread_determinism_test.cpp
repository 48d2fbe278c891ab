#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "core/posecell/synthetic_world.hpp"

namespace bioloc {
namespace {

struct Snapshot {
  std::vector<std::uint32_t> ids;
  std::vector<float> cells;
  Pose2D pose;
  double confidence = 0.0;
};

// A global start plus a few full steps: the regime where every stage runs in parallel.
Snapshot run(int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  static const posecell::synthetic::SyntheticWorld world = posecell::synthetic::makeLRoom(0.1);
  PoseCellLocalizer loc(world.field, world.field, world.free, PoseCellParams{});
  loc.initializeGlobal();
  std::mt19937 rng(6);
  Pose2D truth{1.0, 1.0, 0.3};
  for (int i = 0; i < 4; ++i) {
    const Pose2D motion{0.12, 0.01, 0.05};
    truth = compose(truth, motion);
    loc.update(motion, posecell::synthetic::simulateScan(world, truth, 90, 0.01, rng));
  }
  Snapshot s;
  const posecell::BrickField& f = loc.network().activity();
  s.ids.assign(f.ids().begin(), f.ids().end());
  for (std::size_t i = 0; i < f.size(); ++i)
    s.cells.insert(s.cells.end(), f.data(i), f.data(i) + posecell::kBrickCells);
  s.pose = loc.estimate().pose;
  s.confidence = loc.estimate().confidence;
  return s;
}

TEST(ThreadDeterminism, OneAndTwoThreadsGiveBitIdenticalActivity) {
  const Snapshot one = run(1);
  const Snapshot two = run(2);
  ASSERT_FALSE(one.ids.empty());
  EXPECT_EQ(one.ids, two.ids);
  ASSERT_EQ(one.cells.size(), two.cells.size());
  EXPECT_EQ(std::memcmp(one.cells.data(), two.cells.data(), one.cells.size() * sizeof(float)), 0);
  EXPECT_EQ(one.pose.x, two.pose.x);
  EXPECT_EQ(one.pose.y, two.pose.y);
  EXPECT_EQ(one.pose.theta, two.pose.theta);
  EXPECT_EQ(one.confidence, two.confidence);
}

}  // namespace
}  // namespace bioloc
