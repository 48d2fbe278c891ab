// Outputs are written atomically (temp file + rename): a run that fails or is killed
// while writing never leaves a truncated trajectory that looks complete.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "robustness_support.hpp"

namespace bioloc::robustness {
namespace {

Trajectory straightLine(std::size_t n) {
  Trajectory t(n);
  for (std::size_t k = 0; k < n; ++k) {
    t[k].stamp = 0.01 * static_cast<double>(k);
    t[k].pose = {0.001 * static_cast<double>(k), 2.0, 0.5};
  }
  return t;
}

TEST(AtomicOutput, FailedTrajectoryWriteKeepsThePreviousFile) {
  ScratchDir dir;
  const auto path = dir.file("est.tum");
  writeTum(path, straightLine(10));
  const std::string before = readBytes(path);
  Trajectory bad = straightLine(100);
  bad[60].pose.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(writeTum(path, bad), std::invalid_argument);
  EXPECT_EQ(readBytes(path), before);
  EXPECT_FALSE(std::filesystem::exists(dir.file("est.tum.tmp")));
}

TEST(AtomicOutput, UnwritableDirectoryLeavesNothing) {
  ScratchDir dir;
  const auto path = dir.file("missing") / "est.tum";
  EXPECT_THROW(writeTum(path, straightLine(10)), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir.file("missing")));
}

TEST(AtomicOutput, KilledWriterLeavesNoTruncatedTrajectory) {
  // A child process writes a long trajectory and is killed (SIGKILL: no cleanup) as soon as
  // its temp file appears. Whatever the moment, the target is absent or complete.
  ScratchDir dir;
  const auto path = dir.file("est.tum");
  const auto temp = dir.file("est.tum.tmp");
  constexpr std::size_t kPoses = 400'000;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    writeTum(path, straightLine(kPoses));
    std::_Exit(0);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!std::filesystem::exists(temp) && !std::filesystem::exists(path) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  if (std::filesystem::exists(path)) {
    // The child won the race: the file it renamed into place is whole.
    EXPECT_EQ(readTum(path).size(), kPoses);
  } else {
    EXPECT_TRUE(WIFSIGNALED(status));
    EXPECT_TRUE(std::filesystem::exists(temp)) << "the child was killed before writing";
  }
}

TEST(AtomicOutput, FailedCaseMetaWriteKeepsThePreviousFile) {
  ScratchDir dir;
  const auto path = dir.file("meta.json");
  CaseMeta meta;
  meta.kidnaps = {1.0, 2.0};
  writeCaseMeta(path, meta);
  const std::string before = readBytes(path);
  meta.kidnaps = {2.0, 1.0};  // unsorted: rejected
  EXPECT_THROW(writeCaseMeta(path, meta), std::invalid_argument);
  EXPECT_EQ(readBytes(path), before);
  EXPECT_FALSE(std::filesystem::exists(dir.file("meta.json.tmp")));
}

}  // namespace
}  // namespace bioloc::robustness
