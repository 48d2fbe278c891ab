// posecell.relocalize_below_fit: when the scan stops fitting at the estimate, the pose cells
// search the whole map for it and inject the places found as new hypotheses. Without view
// cells (no mapping run) that is what brings a kidnapped robot back: on the bundled maze's
// two kidnaps it recovers after 0.5 s each, and never without the search (docs/POSECELL.md,
// "Relocalization from the map").
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <filesystem>

#include "bioloc/core/localizer_config.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/map_loader.hpp"

namespace bioloc {
namespace {

const CaseDirectory kKidnap{std::filesystem::path(BIOLOC_DATA_DIR) / "sim-maze-kidnap"};

// The case as `bioloc localize` runs it, but without its landmarks (no view cells).
Trajectory runWithoutViewCells(std::size_t places, std::size_t threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const CaseMeta meta = readCaseMeta(kKidnap.meta());
  LocalizationRunOptions options;
  options.config = localizationPreset("default");
  options.config.posecell.network.relocalize_places = places;
  options.initial_pose = meta.initial_pose;
  if (meta.initial_sigma) options.initial_sigma = *meta.initial_sigma;
  return runLocalization(loadMap(kKidnap.mapYaml()), kKidnap.runLog(), options).trajectory;
}

// Mean position error over the last quarter of the run (after both kidnaps).
double meanErrorAtTheEnd(const Trajectory& estimate) {
  const Trajectory truth = readTum(kKidnap.groundTruth());
  EXPECT_EQ(estimate.size(), truth.size());
  const std::size_t n = std::min(estimate.size(), truth.size());
  double sum = 0.0;
  for (std::size_t i = 3 * n / 4; i < n; ++i) {
    sum += std::hypot(estimate[i].pose.x - truth[i].pose.x, estimate[i].pose.y - truth[i].pose.y);
  }
  return sum / static_cast<double>(n - 3 * n / 4);
}

TEST(MapSearchRelocalization, BringsAKidnappedRobotBackWithoutViewCells) {
  ASSERT_GT(PoseCellParams{}.relocalize_places, 0u);
  EXPECT_LT(meanErrorAtTheEnd(runWithoutViewCells(PoseCellParams{}.relocalize_places, 2)), 0.1);
  EXPECT_GT(meanErrorAtTheEnd(runWithoutViewCells(0, 2)), 1.0);
}

TEST(MapSearchRelocalization, TheSameTrajectoryForOneAndTwoThreads) {
  const Trajectory one = runWithoutViewCells(3, 1);
  const Trajectory two = runWithoutViewCells(3, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].pose.x, two[i].pose.x) << i;
    ASSERT_EQ(one[i].pose.y, two[i].pose.y) << i;
    ASSERT_EQ(one[i].pose.theta, two[i].pose.theta) << i;
  }
}

TEST(MapSearchRelocalization, ThePaperPresetHasNoSearch) {
  EXPECT_EQ(poseCellPreset("paper").relocalize_places, 0u);
}

}  // namespace
}  // namespace bioloc
