// A log without any laser message (empty, comments only, odometry only) used to run and
// write an empty trajectory with exit code 0. runLocalization now refuses it, naming the log.
#include <gtest/gtest.h>

#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/localization_run.hpp"
#include "formats_test_support.hpp"
#include "robustness/robustness_support.hpp"

namespace bioloc {
namespace {

void expectNoLaserError(const std::string& log_text, robustness::Method method) {
  test::ScratchDir dir;
  const auto log = dir.file("run.log");
  test::writeBytes(log, log_text);
  const auto run = [&] {
    (void)runLocalization(robustness::asymmetricRoom().map, log, robustness::runOptions(method));
  };
  test::expectInputError(run, log, 0);
  try {
    run();
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("no laser message (FLASER, RLASER or ROBOTLASER1) in the log"),
        std::string::npos)
        << e.what();
  }
}

class RunWithoutScans : public testing::TestWithParam<robustness::Method> {};

TEST_P(RunWithoutScans, AnEmptyLogIsAnInputError) { expectNoLaserError("", GetParam()); }

TEST_P(RunWithoutScans, ALogOfCommentsOnlyIsAnInputError) {
  expectNoLaserError("# just a comment\n\n# and another\n", GetParam());
}

TEST_P(RunWithoutScans, ALogOfOdometryOnlyIsAnInputError) {
  expectNoLaserError(
      "ODOM 1 3 0 0 0 0 0.0 host 0.0\nODOM 1.1 3 0 0 0 0 0.1 host 0.1\n"
      "PARAM robot_front_laser_max 50 host 0.1\n",
      GetParam());
}

INSTANTIATE_TEST_SUITE_P(BothLocalizers, RunWithoutScans,
                         testing::Values(robustness::Method::PoseCell, robustness::Method::Mcl),
                         robustness::methodName);

}  // namespace
}  // namespace bioloc
