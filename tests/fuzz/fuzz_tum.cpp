// libFuzzer target: readTum (frontend/tum_io.hpp) on arbitrary bytes through a scratch
// file (the reader takes a path).
//
// An accepted trajectory must be finite, in time order, with headings in (-pi, pi], and
// writeTum + readTum must give it back within the writer's printed precision.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>

#include "bioloc/core/error.hpp"
#include "bioloc/core/pose2d.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "fuzz_support.hpp"

namespace {

using bioloc::fuzz::near;

// writeTum prints stamp, x, y with 6 decimals and the quaternion with 9.
constexpr double kPositionTolerance = 1e-6;
constexpr double kYawTolerance = 1e-7;
constexpr double kRelativeTolerance = 1e-15;

void checkTrajectory(const bioloc::Trajectory& t) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bioloc::StampedPose& p = t[i];
    BIOLOC_FUZZ_CHECK(std::isfinite(p.stamp) && std::isfinite(p.pose.x) && std::isfinite(p.pose.y));
    BIOLOC_FUZZ_CHECK(p.pose.theta > -std::numbers::pi && p.pose.theta <= std::numbers::pi);
    if (i > 0) BIOLOC_FUZZ_CHECK(p.stamp >= t[i - 1].stamp);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& dir = bioloc::fuzz::scratch();
  const auto input = dir.write("input.tum", bioloc::fuzz::asText(data, size));
  bioloc::Trajectory trajectory;
  try {
    trajectory = bioloc::readTum(input);
  } catch (const bioloc::InputError& e) {
    BIOLOC_FUZZ_CHECK(e.source() == input.string());
    return 0;
  }
  checkTrajectory(trajectory);

  const auto output = dir.file("roundtrip.tum");
  bioloc::writeTum(output, trajectory);
  const bioloc::Trajectory back = bioloc::readTum(output);
  BIOLOC_FUZZ_CHECK(back.size() == trajectory.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    const bioloc::StampedPose& a = trajectory[i];
    const bioloc::StampedPose& b = back[i];
    BIOLOC_FUZZ_CHECK(near(a.stamp, b.stamp, kPositionTolerance, kRelativeTolerance));
    BIOLOC_FUZZ_CHECK(near(a.pose.x, b.pose.x, kPositionTolerance, kRelativeTolerance));
    BIOLOC_FUZZ_CHECK(near(a.pose.y, b.pose.y, kPositionTolerance, kRelativeTolerance));
    BIOLOC_FUZZ_CHECK(std::abs(bioloc::normalizeAngle(a.pose.theta - b.pose.theta)) <=
                      kYawTolerance);
  }
  return 0;
}
