// The reported covariance matches the errors on a simulated tracking run (docs/
// CONFIDENCE.md, "Measured"): over the `tracking` poses of sim-maze-tracking, both methods'
// NEES lies in a band around its expected 3 and most poses lie inside their 95 % ellipse.
// The covariance before the scan-fit rule (the packet's spread) gave NEES 0.065 for the
// pose cells; MCL's cluster covariance 0.59 here and 47 on Freiburg 079.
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

const CaseDirectory kCase{std::filesystem::path(BIOLOC_DATA_DIR) / "sim-maze-tracking"};

// One run as `bioloc compare` makes it (default preset, seed 1, the case's prior).
LocalizationRunResult runCase(LocalizationMethod method, std::size_t threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const CaseMeta meta = readCaseMeta(kCase.meta());
  LocalizationRunOptions options;
  options.method = method;
  options.config = localizationPreset("default");
  options.config.mcl.seed = 1;
  options.config.posecell.network.seed = 1;
  options.initial_pose = meta.initial_pose;
  if (meta.initial_sigma) options.initial_sigma = *meta.initial_sigma;
  options.keep_estimates = true;
  return runLocalization(loadMap(kCase.mapYaml()), kCase.runLog(), options);
}

class CovarianceCalibration : public testing::TestWithParam<LocalizationMethod> {};

TEST_P(CovarianceCalibration, NeesNearThreeOnASimulatedTrackingRun) {
  const LocalizationRunResult run = runCase(GetParam(), 1);
  StatusEvaluationInput input;
  input.statuses = statusRecords(run);
  const StatusReport report = evaluateStatus(run.trajectory, readTum(kCase.groundTruth()), input);
  ASSERT_GT(report.nees.n, 1000u);
  EXPECT_EQ(report.nees.singular, 0u);
  ASSERT_TRUE(report.nees.mean_nees.has_value());
  // Measured 1.42 (pose cells) and 2.56 (MCL); the band is about a factor 2 either way.
  EXPECT_GE(*report.nees.mean_nees, 1.0);
  EXPECT_LE(*report.nees.mean_nees, 6.0);
  // Measured 99.3 % and 96.7 % inside the 95 % ellipse.
  EXPECT_GE(report.nees.coverage, 0.9);
  EXPECT_LT(report.nees.coverage, 1.0);
}

TEST_P(CovarianceCalibration, TheSameCovariancesForOneAndTwoThreads) {
  const LocalizationRunResult one = runCase(GetParam(), 1);
  const LocalizationRunResult two = runCase(GetParam(), 2);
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
