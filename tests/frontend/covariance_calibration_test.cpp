// The reported covariance matches the errors (docs/CONFIDENCE.md, "Measured"): over the
// `tracking` poses of a tracking run, both methods' NEES lies in a band around its expected
// 3 and most poses lie inside their 95 % ellipse: on the real Freiburg 079 log, on the
// campus (a 0.1 m map, where the map's quantization dominates: without it the pose cells'
// NEES was 14.7) and on the simulated maze, whose walls lie on cell boundaries, so the
// quantization term makes it conservative there. The covariance before the scan-fit rule
// (the packet's spread) gave NEES 0.065 for the pose cells on the maze; MCL's cluster
// covariance 0.59 there and 47 on Freiburg 079.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <filesystem>
#include <string>

#include "bioloc/core/localizer_config.hpp"
#include "bioloc/core/status_evaluation.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "bioloc/frontend/run_status_records.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/map_loader.hpp"

namespace bioloc {
namespace {

CaseDirectory bundled(const char* name) {
  return CaseDirectory{std::filesystem::path(BIOLOC_DATA_DIR) / name};
}

// One run as `bioloc compare` makes it (default preset, seed 1, the case's prior).
LocalizationRunResult runCase(const CaseDirectory& dir, LocalizationMethod method,
                              std::size_t threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const CaseMeta meta = readCaseMeta(dir.meta());
  LocalizationRunOptions options;
  options.method = method;
  options.config = localizationPreset("default");
  options.config.mcl.seed = 1;
  options.config.posecell.network.seed = 1;
  options.initial_pose = meta.initial_pose;
  if (meta.initial_sigma) options.initial_sigma = *meta.initial_sigma;
  options.keep_estimates = true;
  return runLocalization(loadMap(dir.mapYaml()), dir.runLog(), options);
}

class CovarianceCalibration : public testing::TestWithParam<LocalizationMethod> {};

struct Band {
  double min_nees, max_nees, min_coverage;
};

void expectCalibrated(const char* name, LocalizationMethod method, const Band& band) {
  SCOPED_TRACE(name);
  const CaseDirectory dir = bundled(name);
  const LocalizationRunResult run = runCase(dir, method, 1);
  StatusEvaluationInput input;
  input.statuses = statusRecords(run);
  const StatusReport report = evaluateStatus(run.trajectory, readTum(dir.groundTruth()), input);
  ASSERT_GT(report.nees.n, 1000u);
  EXPECT_EQ(report.nees.singular, 0u);
  ASSERT_TRUE(report.nees.mean_nees.has_value());
  EXPECT_GE(*report.nees.mean_nees, band.min_nees);
  EXPECT_LE(*report.nees.mean_nees, band.max_nees);
  EXPECT_GE(report.nees.coverage, band.min_coverage);
  EXPECT_LT(report.nees.coverage, 1.0);
}

// Measured NEES / coverage, pose cells and MCL: 3.81 / 89.5 % and 3.57 / 89.1 %.
TEST_P(CovarianceCalibration, NeesNearThreeOnTheRealLog) {
  expectCalibrated("fr079-tracking", GetParam(), {2.0, 6.0, 0.85});
}

// Measured 2.53 / 97.2 % and 3.25 / 92.2 %.
TEST_P(CovarianceCalibration, NeesNearThreeOnTheCampus) {
  expectCalibrated("sim-campus-tracking", GetParam(), {1.5, 6.0, 0.88});
}

// Measured 0.90 / 99.8 % and 1.41 / 99.4 %: conservative, never overconfident.
TEST_P(CovarianceCalibration, ConservativeOnTheSimulatedMaze) {
  expectCalibrated("sim-maze-tracking", GetParam(), {0.6, 6.0, 0.95});
}

TEST_P(CovarianceCalibration, TheSameCovariancesForOneAndTwoThreads) {
  const LocalizationRunResult one = runCase(bundled("sim-maze-tracking"), GetParam(), 1);
  const LocalizationRunResult two = runCase(bundled("sim-maze-tracking"), GetParam(), 2);
  ASSERT_EQ(one.estimates.size(), two.estimates.size());
  for (std::size_t i = 0; i < one.estimates.size(); ++i) {
    ASSERT_EQ(one.estimates[i].covariance, two.estimates[i].covariance) << "pose " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(BothMethods, CovarianceCalibration,
                         testing::Values(LocalizationMethod::PoseCell, LocalizationMethod::Mcl),
                         [](const testing::TestParamInfo<LocalizationMethod>& param_info) {
                           return std::string(methodName(param_info.param));
                         });

}  // namespace
}  // namespace bioloc
