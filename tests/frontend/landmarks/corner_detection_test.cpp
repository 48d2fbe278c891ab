// detectCornersAlongScan on exact, hand-made point sequences: where the curvature peaks,
// what cuts a sequence, and the suppression and ranking rules.

#include "bioloc/frontend/landmarks/corner_detection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <cmath>
#include <numbers>
#include <vector>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

using Points = std::vector<Eigen::Vector2f>;

// Samples every `step` metres along the polyline through `vertices` (vertices included).
Points samplePolyline(const Points& vertices, float step) {
  Points out;
  for (std::size_t v = 0; v + 1 < vertices.size(); ++v) {
    const Eigen::Vector2f a = vertices[v];
    const Eigen::Vector2f b = vertices[v + 1];
    const int n = static_cast<int>(std::lround((b - a).norm() / step));
    for (int i = 0; i < n; ++i)
      out.push_back(a + (b - a) * (static_cast<float>(i) / static_cast<float>(n)));
  }
  out.push_back(vertices.back());
  return out;
}

const Eigen::Vector2f kOrigin(0.0f, 0.0f);

TEST(CornerDetection, RightAngleGivesOneCornerAtTheVertexWithCurvatureOneFifth) {
  const Points l = samplePolyline({{3, -1}, {3, 1}, {1, 1}}, 0.05f);
  for (const bool refine : {false, true}) {
    const auto corners = detectCornersAlongScan(
        l, kOrigin, false, ViewCellParams{.refine_at_arm_intersection = refine});
    ASSERT_EQ(corners.size(), 1u);
    EXPECT_LT((corners[0].position - Eigen::Vector2f(3, 1)).norm(), 1e-5f);
    EXPECT_NEAR(corners[0].curvature, 0.2, 0.01);  // equal arms: λ ratio 1/24 : 1/6
  }
}

TEST(CornerDetection, StraightWallHasNoCorner) {
  const Points wall = samplePolyline({{2, -3}, {2, 3}}, 0.05f);
  EXPECT_TRUE(detectCornersAlongScan(wall, kOrigin, false, ViewCellParams{}).empty());
}

TEST(CornerDetection, RefinementRecoversAVertexBetweenSamples) {
  // Samples every 7 cm, the nearest 3.5 cm short of the vertex (3, 1) on both arms.
  Points l;
  for (int i = 27; i >= 0; --i) l.emplace_back(3.0f, 0.965f - 0.07f * static_cast<float>(i));
  for (int i = 0; i < 28; ++i) l.emplace_back(2.965f - 0.07f * static_cast<float>(i), 1.0f);
  const auto raw = detectCornersAlongScan(l, kOrigin, false,
                                          ViewCellParams{.refine_at_arm_intersection = false});
  const auto refined = detectCornersAlongScan(l, kOrigin, false, ViewCellParams{});
  ASSERT_EQ(raw.size(), 1u);
  ASSERT_EQ(refined.size(), 1u);
  EXPECT_GT((raw[0].position - Eigen::Vector2f(3, 1)).norm(), 0.02f);
  EXPECT_LT((refined[0].position - Eigen::Vector2f(3, 1)).norm(), 1e-4f);
}

TEST(CornerDetection, RangeJumpCutsTheSequenceSoNoWindowSpansIt) {
  // A near wall y = 1 ending at (2, 1), then a wall x = 2.1 behind it from (2.1, 1.15) on.
  // Uncut, the 0.18 m step looks like a corner; cut, each side ends a surface.
  Points scan = samplePolyline({{-1, 1}, {2, 1}}, 0.05f);
  const Points far = samplePolyline({{2.1f, 1.15f}, {2.1f, 3}}, 0.05f);
  scan.insert(scan.end(), far.begin(), far.end());
  const ViewCellParams uncut{.break_distance = 0.3, .break_range_fraction = 0.05};
  EXPECT_FALSE(detectCornersAlongScan(scan, kOrigin, false, uncut).empty());
  const ViewCellParams cut{
      .break_distance = 0.1, .break_range_fraction = 0.0, .occluding_edges = false};
  EXPECT_TRUE(detectCornersAlongScan(scan, kOrigin, false, cut).empty());
  // With occluding edges, the near wall's end (2, 1) is the one landmark: it is where that
  // wall stops, wherever it is seen from. The far side of the jump is only a shadow.
  ViewCellParams edges = cut;
  edges.occluding_edges = true;
  const auto found = detectCornersAlongScan(scan, kOrigin, false, edges);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0].position - Eigen::Vector2f(2, 1)).norm(), 1e-5f);
}

TEST(CornerDetection, OccludingEdgesIgnoreAWallSeenAtAGrazingAngle) {
  // One straight wall whose samples spread out with range: the spacing grows past the break
  // limit, but the jump continues the wall's line, so no end of anything is seen.
  Points wall;
  for (int i = 0; i < 40; ++i) {
    const float a = 0.2f + 0.035f * static_cast<float>(i);
    wall.emplace_back(1.0f / std::tan(a) * 1.0f, 1.0f);
  }
  std::reverse(wall.begin(), wall.end());
  const ViewCellParams edges{.break_distance = 0.1, .break_range_fraction = 0.0};
  EXPECT_TRUE(detectCornersAlongScan(wall, kOrigin, false, edges).empty());
}

TEST(CornerDetection, PointsNearTheEndsOfAnOpenSequenceAreNotCorners) {
  // The corner is 3 samples from the start: fewer than k = 5 neighbours on that side.
  const Points l = samplePolyline({{3, 0.85f}, {3, 1}, {1, 1}}, 0.05f);
  EXPECT_TRUE(detectCornersAlongScan(l, kOrigin, false, ViewCellParams{}).empty());
}

TEST(CornerDetection, ClosedRingWrapsAround) {
  // A square room around the origin, starting mid-wall: all four corners, in ring order,
  // and the same four when the sequence starts at a corner (which only a ring can see).
  const Points square =
      samplePolyline({{2, 0}, {2, 2}, {-2, 2}, {-2, -2}, {2, -2}, {2, -0.05f}}, 0.05f);
  const auto corners = detectCornersAlongScan(square, kOrigin, true, ViewCellParams{});
  ASSERT_EQ(corners.size(), 4u);
  const Eigen::Vector2f expected[] = {{2, 2}, {-2, 2}, {-2, -2}, {2, -2}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT((corners[i].position - expected[i]).norm(), 1e-4f) << i;
  }
  const Points from_corner =
      samplePolyline({{2, 2}, {-2, 2}, {-2, -2}, {2, -2}, {2, 1.95f}}, 0.05f);
  EXPECT_EQ(detectCornersAlongScan(from_corner, kOrigin, true, ViewCellParams{}).size(), 4u);
  EXPECT_EQ(detectCornersAlongScan(from_corner, kOrigin, false, ViewCellParams{}).size(), 3u);
}

TEST(CornerDetection, SuppressionKeepsTheStrongerOfTwoNearbyCorners) {
  // Two right angles 0.2 m apart: within 0.3 m of each other only one survives.
  const Points zigzag = samplePolyline({{3, -2}, {3, 0}, {2.8f, 0}, {2.8f, 2}}, 0.02f);
  ViewCellParams params;
  params.corner_suppression_radius = 0.3;
  const auto one = detectCornersAlongScan(zigzag, kOrigin, false, params);
  params.corner_suppression_radius = 0.1;
  const auto two = detectCornersAlongScan(zigzag, kOrigin, false, params);
  EXPECT_EQ(one.size(), 1u);
  EXPECT_EQ(two.size(), 2u);
}

TEST(CornerDetection, MaxCornersKeepsTheStrongestInScanOrder) {
  // Turns of decreasing sharpness: 90°, 60° and 45° (headings 0°, 90°, 150°, 195°).
  const Points path =
      samplePolyline({{0, 0}, {2, 0}, {2, 2}, {0.268f, 3}, {-1.664f, 2.482f}}, 0.05f);
  ViewCellParams params;
  params.corner_curvature_min = 0.03;  // a 45° turn with equal arms scores 0.042
  const auto all = detectCornersAlongScan(path, kOrigin, false, params);
  ASSERT_EQ(all.size(), 3u);
  params.max_corners = 2;
  const auto kept = detectCornersAlongScan(path, kOrigin, false, params);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_LT(kept[0].index, kept[1].index);
  EXPECT_EQ(kept[0].index, all[0].index);  // the two sharpest turns come first along the path
  EXPECT_EQ(kept[1].index, all[1].index);
}

TEST(CornerDetection, TooFewPointsGiveNoCorners) {
  const Points l = samplePolyline({{3, 0.8f}, {3, 1}, {2.8f, 1}}, 0.05f);  // 9 < 2k + 1
  EXPECT_TRUE(detectCornersAlongScan(l, kOrigin, true, ViewCellParams{}).empty());
  EXPECT_TRUE(detectCornersAlongScan({}, kOrigin, true, ViewCellParams{}).empty());
}

TEST(CornerDetection, RejectsParametersOutOfRange) {
  const Points none;
  const auto rejects = [&](auto&& edit) {
    ViewCellParams params;
    edit(params);
    EXPECT_THROW(detectCornersAlongScan(none, kOrigin, false, params), ConfigError);
  };
  rejects([](ViewCellParams& p) { p.voxel_size = 0; });
  rejects([](ViewCellParams& p) { p.voxel_size = NAN; });
  rejects([](ViewCellParams& p) { p.curvature_neighbours = 0; });
  rejects([](ViewCellParams& p) { p.corner_curvature_min = 0.6; });
  rejects([](ViewCellParams& p) { p.corner_suppression_radius = -1; });
  rejects([](ViewCellParams& p) { p.max_corners = 0; });
  rejects([](ViewCellParams& p) { p.break_distance = INFINITY; });
  rejects([](ViewCellParams& p) { p.break_range_fraction = -0.1; });
  rejects([](ViewCellParams& p) { p.refine_max_arm_residual = -0.01; });
}

}  // namespace
}  // namespace bioloc
