// posecell.observation_field_sigma and observation_field_min_resolutions: the observation
// update reads a field of its own, wider than the refinement's. On the bundled campus (long beams,
// 0.1 m cells on a 0.1 m map) a start 3 m wide around the truth then settles on the truth; with the
// shared 0.1 m field the network settles 7.7 m away (docs/PERFORMANCE.md, "The bundled campus
// case").
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/core/localizer_config.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/carmen_writer.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/map_loader.hpp"
#include "support/scratch_files.hpp"

namespace bioloc {
namespace {

const CaseDirectory kCampus{std::filesystem::path(BIOLOC_DATA_DIR) / "sim-campus-global"};

// The pose cells from a wide Gaussian around the first true pose.
Trajectory runFromAWidePrior(double observation_field_sigma, std::size_t threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const Trajectory truth = readTum(kCampus.groundTruth());
  LocalizationRunOptions options;
  options.config = localizationPreset("default");
  options.config.posecell.observation_field_sigma = observation_field_sigma;
  // Enough samples to put activity on the true pose's cells within a 3 m, 3 rad spread.
  options.config.posecell.network.init_samples = 100000;
  options.initial_pose = truth.front().pose;
  options.initial_sigma = {3.0, 3.0};
  return runLocalization(loadMap(kCampus.mapYaml()), kCampus.runLog(), options).trajectory;
}

// Mean position error over the poses after the first `skip`.
double meanErrorAfter(const Trajectory& estimate, std::size_t skip) {
  const Trajectory truth = readTum(kCampus.groundTruth());
  EXPECT_EQ(estimate.size(), truth.size());
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = skip; i < estimate.size() && i < truth.size(); ++i) {
    sum += std::hypot(estimate[i].pose.x - truth[i].pose.x, estimate[i].pose.y - truth[i].pose.y);
    ++n;
  }
  return n == 0 ? INFINITY : sum / static_cast<double>(n);
}

TEST(ObservationField, AWiderObservationFieldKeepsTheTruePoseOnTheCampus) {
  const Trajectory wide = runFromAWidePrior(0.2, 2);
  // The shared 0.1 m field loses the truth from the same start: more than 1 m off on
  // average after the first 50 scans (measured; not run here, because a lost belief makes
  // the run 20 times slower).
  EXPECT_LT(meanErrorAfter(wide, 50), 0.25);
}

TEST(ObservationField, TheSameTrajectoryForOneAndTwoThreads) {
  const Trajectory one = runFromAWidePrior(0.2, 1);
  const Trajectory two = runFromAWidePrior(0.2, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].pose.x, two[i].pose.x) << i;
    ASSERT_EQ(one[i].pose.y, two[i].pose.y) << i;
    ASSERT_EQ(one[i].pose.theta, two[i].pose.theta) << i;
  }
}

TEST(ObservationField, TheFieldIsAtLeastTwoMapResolutionsWideByDefault) {
  PoseCellSetup setup;  // field_sigma 0.1 m
  // A 0.05 m map: already two resolutions, so the refinement's field is shared.
  EXPECT_EQ(observationFieldSigma(setup, 0.05), setup.field.sigma);
  EXPECT_DOUBLE_EQ(observationFieldSigma(setup, 0.1), 0.2);
  setup.observation_field_min_resolutions = 0.0;
  EXPECT_EQ(observationFieldSigma(setup, 0.1), setup.field.sigma);
  setup.observation_field_min_resolutions = 3.0;
  EXPECT_DOUBLE_EQ(observationFieldSigma(setup, 0.1), 0.3);
  setup.observation_field_sigma = 0.15;  // an explicit sigma wins
  EXPECT_EQ(observationFieldSigma(setup, 0.1), 0.15);
}

// The campus log cut after its first `scans` scans (every message up to the next scan).
std::filesystem::path firstScansOfTheCampus(const test::ScratchDir& dir, std::size_t scans) {
  const std::filesystem::path path = dir.file("run.log");
  carmen::LogReader reader(kCampus.runLog());
  carmen::LogWriter writer(path);
  std::size_t seen = 0;
  while (const std::optional<carmen::Message> m = reader.next()) {
    if (std::holds_alternative<carmen::LaserMessage>(*m) && seen++ == scans) break;
    writer.write(*m);
  }
  writer.close();
  return path;
}

// Position error of the last pose of a global start over the campus's first `scans` scans.
double lastErrorOfAGlobalStart(const LocalizationConfig& config, std::size_t scans) {
  const test::ScratchDir dir;
  LocalizationRunOptions options;
  options.config = config;
  const Trajectory run =
      runLocalization(loadMap(kCampus.mapYaml()), firstScansOfTheCampus(dir, scans), options)
          .trajectory;
  const Trajectory truth = readTum(kCampus.groundTruth());
  EXPECT_EQ(run.size(), scans);
  if (run.empty() || run.size() > truth.size()) return INFINITY;
  const Pose2D& a = run.back().pose;
  const Pose2D& b = truth[run.size() - 1].pose;
  return std::hypot(a.x - b.x, a.y - b.y);
}

TEST(ObservationField, TheDefaultGlobalStartConvergesOnTheCampus) {
  // Converged after 3 scans (0.4 s of log) with the defaults. The refinement's 0.1 m field
  // on the 0.1 m map, measured to every occupied cell (flat inside the filled buildings),
  // settles on a wrong place 38-76 m away; either the surface field or the wider
  // observation field alone converges (docs/POSECELL.md).
  constexpr std::size_t kScans = 15;
  EXPECT_LT(lastErrorOfAGlobalStart(localizationPreset("default"), kScans), 0.3);
  LocalizationConfig narrow = localizationPreset("default");
  narrow.posecell.observation_field_min_resolutions = 0.0;
  EXPECT_LT(lastErrorOfAGlobalStart(narrow, kScans), 0.3);
  narrow.posecell.field.from_surfaces = false;
  EXPECT_GT(lastErrorOfAGlobalStart(narrow, kScans), 5.0);
}

TEST(ObservationField, ANegativeSigmaIsRejectedByName) {
  LocalizationConfig config = localizationPreset("default");
  config.posecell.observation_field_sigma = -0.1;
  try {
    validate(config);
    FAIL() << "accepted a negative observation_field_sigma";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("posecell.observation_field_sigma"), std::string::npos)
        << e.what();
  }
}

TEST(ObservationField, ANegativeMinimumIsRejectedByName) {
  LocalizationConfig config = localizationPreset("default");
  config.posecell.observation_field_min_resolutions = -1.0;
  try {
    validate(config);
    FAIL() << "accepted a negative observation_field_min_resolutions";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("posecell.observation_field_min_resolutions"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bioloc
