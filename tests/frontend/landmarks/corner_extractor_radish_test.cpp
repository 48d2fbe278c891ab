// CornerExtractor on real scans: the bundled Radish Freiburg 079 log (SICK LMS, 180°,
// 360 beams, corrected poses). Prints the distribution of corners per scan and checks that
// consecutive scans, placed by their corrected poses, reproduce each other's corners.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <variant>
#include <vector>

#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/landmarks/corner_extractor.hpp"

namespace bioloc {
namespace {

struct PosedScan {
  LaserScan scan;
  Pose2D pose;
};

// Every laser scan of the log; the corrected log's laser pose is the robot's true pose.
std::vector<PosedScan> readRadishScans() {
  carmen::LogReader reader(std::filesystem::path(BIOLOC_DATA_DIR) / "radish" /
                           "freiburg-079-corrected.log.gz");
  std::vector<PosedScan> scans;
  while (const auto message = reader.next()) {
    if (const auto* laser = std::get_if<carmen::LaserMessage>(&*message)) {
      scans.push_back({laser->scan, laser->laser_pose});
    }
  }
  return scans;
}

const std::vector<PosedScan>& radishScans() {
  static const std::vector<PosedScan> scans = readRadishScans();
  return scans;
}

std::vector<Eigen::Vector2f> inWorld(const Landmark& landmark, const Pose2D& pose) {
  std::vector<Eigen::Vector2f> out;
  for (const Eigen::Vector2f& c : landmark.corners) {
    const Pose2D w = compose(pose, {c.x(), c.y(), 0.0});
    out.emplace_back(static_cast<float>(w.x), static_cast<float>(w.y));
  }
  return out;
}

TEST(CornerExtractorRadish, SaneNumberOfCornersPerScan) {
  const auto& scans = radishScans();
  ASSERT_GT(scans.size(), 4000u);
  const ViewCellParams params;
  const CornerExtractor extractor(params);
  std::vector<std::size_t> counts;
  for (std::size_t i = 0; i < scans.size(); i += 10) {
    const LaserScan& scan = scans[i].scan;
    const Landmark landmark = extractor.extract(scan);
    for (const Eigen::Vector2f& c : landmark.corners) {
      ASSERT_TRUE(c.allFinite());
      ASSERT_LT(c.norm(), scan.range_max);
      ASSERT_GE(c.x(), -0.1f) << "a 180° scan sees nothing behind the robot";
    }
    counts.push_back(landmark.corners.size());
  }
  std::sort(counts.begin(), counts.end());
  const auto quantile = [&](double q) {
    return counts[static_cast<std::size_t>(q * static_cast<double>(counts.size() - 1))];
  };
  const std::size_t usable = static_cast<std::size_t>(std::count_if(
      counts.begin(), counts.end(), [&](std::size_t n) { return n >= params.min_corners; }));
  std::printf(
      "freiburg 079, %zu scans: corners per scan min %zu, q10 %zu, q25 %zu, median %zu, "
      "q75 %zu, q90 %zu, max %zu; %.1f %% have >= %zu\n",
      counts.size(), counts.front(), quantile(0.1), quantile(0.25), quantile(0.5), quantile(0.75),
      quantile(0.9), counts.back(),
      100.0 * static_cast<double>(usable) / static_cast<double>(counts.size()), params.min_corners);
  // Measured (docs/LANDMARKS.md): median 4, 62 % of the scans with >= 4 corners. The bounds
  // leave a margin for changes that are not regressions.
  EXPECT_LE(counts.back(), params.max_corners);
  EXPECT_GE(quantile(0.5), 3u);
  EXPECT_LE(quantile(0.5), 12u);
  EXPECT_GT(static_cast<double>(usable), 0.5 * static_cast<double>(counts.size()));
}

TEST(CornerExtractorRadish, ConsecutiveScansReproduceTheirCorners) {
  // Consecutive scans are a few centimetres to ~0.3 m apart; the corrected poses are good to
  // a few centimetres, so a 10 cm tolerance is about pose error, not the extractor.
  const auto& scans = radishScans();
  const CornerExtractor extractor{ViewCellParams{}};
  std::size_t corners = 0;
  std::size_t reproduced = 0;
  for (std::size_t i = 0; i + 1 < scans.size(); i += 25) {
    const auto a = inWorld(extractor.extract(scans[i].scan), scans[i].pose);
    const auto b = inWorld(extractor.extract(scans[i + 1].scan), scans[i + 1].pose);
    for (const Eigen::Vector2f& c : a) {
      float best = INFINITY;
      for (const Eigen::Vector2f& d : b) best = std::min(best, (c - d).norm());
      reproduced += best < 0.1f ? 1 : 0;
    }
    corners += a.size();
  }
  const double share = static_cast<double>(reproduced) / static_cast<double>(corners);
  std::printf("freiburg 079: %zu corners, %.1f %% reproduced by the next scan within 10 cm\n",
              corners, 100.0 * share);
  // Measured: ~60 %. The rest are mostly corners of clutter that come and go between scans
  // (a third of the misses are over 0.5 m from any corner of the next scan).
  EXPECT_GT(share, 0.5);
}

}  // namespace
}  // namespace bioloc
