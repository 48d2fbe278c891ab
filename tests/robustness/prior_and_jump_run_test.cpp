// Through runLocalization, both methods treat a bad prior and an odometry jump off the map
// the same way: `--initial-pose nan,0,0` or `--initial-sigma -1,...` made the pose cells
// start globally in silence while MCL refused them; after a 1e6 m jump MCL ended far off
// the map with no re-initialization reported, while the pose cells counted theirs.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "robustness_support.hpp"

namespace bioloc::robustness {
namespace {

class PriorAndJump : public testing::TestWithParam<Method> {};

std::string runError(const LocalizationRunOptions& options) {
  ScratchDir dir;
  writeLog(dir.file("run.log"), driveScans(5));
  try {
    (void)runLocalization(asymmetricRoom().map, dir.file("run.log"), options);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    return e.what();
  }
  return {};
}

TEST_P(PriorAndJump, ANonFiniteInitialPoseIsAConfigError) {
  LocalizationRunOptions o = runOptions(GetParam());
  o.initial_pose = Pose2D{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
  const std::string what = runError(o);
  EXPECT_NE(what.find("initial pose (nan, 0, 0)"), std::string::npos) << what;
}

TEST_P(PriorAndJump, ANegativeInitialSigmaIsAConfigError) {
  LocalizationRunOptions o = runOptions(GetParam());
  o.initial_sigma = {-1.0, 0.1};
  const std::string what = runError(o);
  EXPECT_NE(what.find("initial sigma_xy = -1 m"), std::string::npos) << what;
  o.initial_sigma = {0.2, std::numeric_limits<double>::infinity()};
  EXPECT_NE(runError(o).find("initial sigma_theta = inf rad"), std::string::npos);
}

TEST_P(PriorAndJump, AMegametreJumpIsReportedAsAReinitialization) {
  ScratchDir dir;
  std::vector<LogScan> scans = driveScans(20);
  for (std::size_t k = 10; k < scans.size(); ++k) scans[k].odom.x += 1e6;
  writeLog(dir.file("run.log"), scans);
  const LocalizationRunResult r =
      runLocalization(asymmetricRoom().map, dir.file("run.log"), runOptions(GetParam()));
  expectOnePosePerScan(r, scans);
  EXPECT_GE(r.reinitializations, 1u);
  // Re-initialized over the free space: the answers stay on the 8 m x 6 m room.
  const Pose2D last = r.trajectory.back().pose;
  EXPECT_GE(last.x, -0.5);
  EXPECT_LE(last.x, 8.5);
  EXPECT_GE(last.y, -0.5);
  EXPECT_LE(last.y, 6.5);
}

TEST_P(PriorAndJump, AParameterOutOfRangeIsRefusedBeforeAnyWork) {
  LocalizationRunOptions o = runOptions(GetParam());
  o.config.posecell.network.cell_size_xy = 0.001;
  o.config.mcl.sigma_hit = -1.0;
  const std::string what = runError(o);
  EXPECT_NE(what.find(GetParam() == Method::PoseCell ? "posecell.cell_size_xy" : "mcl.sigma_hit"),
            std::string::npos)
      << what;
}

INSTANTIATE_TEST_SUITE_P(BothLocalizers, PriorAndJump,
                         testing::Values(Method::PoseCell, Method::Mcl), methodName);

}  // namespace
}  // namespace bioloc::robustness
