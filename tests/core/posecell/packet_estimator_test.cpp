#include "bioloc/core/posecell/packet_estimator.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/posecell/dense_reference.hpp"

namespace bioloc::posecell {
namespace {

namespace ref = reference;

PoseCellGeometry wideGeometry() {
  GridGeometry map;
  map.resolution = 0.1;
  map.width = 50;
  map.height = 40;
  return PoseCellGeometry::covering(map, 0.1, 2.0 * std::numbers::pi / 36.0);
}

void blob(BrickField& f, int cx, int cy, int ct, double peak, int radius, double sigma) {
  for (int t = -radius; t <= radius; ++t) {
    for (int y = -radius; y <= radius; ++y) {
      for (int x = -radius; x <= radius; ++x) {
        const double d2 = x * x + y * y + t * t;
        f.addValue(cx + x, cy + y, ct + t,
                   static_cast<float>(peak * std::exp(-d2 / (2.0 * sigma * sigma))));
      }
    }
  }
}

TEST(PacketEstimator, PicksTheHeavierOfTwoPackets) {
  const PoseCellGeometry g = wideGeometry();
  BrickField field(g);
  blob(field, 10, 10, 5, 1.0, 2, 0.8);   // light but tall
  blob(field, 35, 25, 20, 0.8, 4, 1.5);  // heavier: wider
  PacketEstimator estimator;
  const PacketEstimate e = estimator.estimate(field, 0.0f);
  ASSERT_TRUE(e.valid);
  EXPECT_EQ(e.packets, 2u);
  EXPECT_NEAR(e.pose.x, g.centerX(35), 1e-6);
  EXPECT_NEAR(e.pose.y, g.centerY(25), 1e-6);
  EXPECT_NEAR(e.pose.theta, g.centerTheta(20), 1e-6);
  // Confidence: the winner's share of all activity.
  double light = 0.0, heavy = 0.0;
  field.forEachActive([&](int x, int, int, float v) { (x < 20 ? light : heavy) += v; });
  EXPECT_NEAR(e.confidence, heavy / (light + heavy), 1e-6);
}

TEST(PacketEstimator, ListsTheCompetingPacketsHeaviestFirst) {
  const PoseCellGeometry g = wideGeometry();
  BrickField field(g);
  blob(field, 10, 10, 5, 1.0, 2, 0.8);
  blob(field, 35, 25, 20, 0.8, 4, 1.5);
  blob(field, 40, 5, 30, 0.5, 1, 0.8);  // the lightest
  PacketEstimator estimator;
  const PacketEstimate e = estimator.estimate(field, 0.0f);
  ASSERT_TRUE(e.valid);
  ASSERT_EQ(e.heaviest.size(), 3u);
  EXPECT_NEAR(e.heaviest[0].pose.x, g.centerX(35), 1e-6);
  EXPECT_NEAR(e.heaviest[1].pose.x, g.centerX(10), 1e-6);
  EXPECT_NEAR(e.heaviest[1].pose.y, g.centerY(10), 1e-6);
  EXPECT_NEAR(e.heaviest[1].pose.theta, g.centerTheta(5), 1e-6);
  EXPECT_NEAR(e.heaviest[2].pose.x, g.centerX(40), 1e-6);
  double mass[3] = {0.0, 0.0, 0.0};
  field.forEachActive(
      [&](int x, int y, int, float v) { mass[x < 20 ? 1 : (y < 12 ? 2 : 0)] += v; });
  const double total = mass[0] + mass[1] + mass[2];
  for (int r = 0; r < 3; ++r)
    EXPECT_NEAR(e.heaviest[static_cast<std::size_t>(r)].weight, mass[r] / total, 1e-6);
  EXPECT_EQ(e.confidence, e.heaviest[0].weight);
  EXPECT_EQ(e.covariance, e.heaviest[0].covariance);
  // The light, tight packet is narrower than the wide one.
  EXPECT_LT(e.heaviest[1].covariance(0, 0), e.heaviest[0].covariance(0, 0));
}

TEST(PacketEstimator, ThetaWrapsAcrossZeroWithACircularMean) {
  const PoseCellGeometry g = wideGeometry();
  BrickField field(g);
  // Layers 35, 0 and 1 (i.e. -10, 0, +10 degrees) with weights 1, 2, 3.
  field.addValue(20, 20, 35, 1.0f);
  field.addValue(20, 20, 0, 2.0f);
  field.addValue(20, 20, 1, 3.0f);
  PacketEstimator estimator;
  const PacketEstimate e = estimator.estimate(field, 0.0f);
  EXPECT_EQ(e.packets, 1u);  // one packet, not two split at the seam
  EXPECT_EQ(e.packet_cells, 3u);
  const double k = g.cell_size_theta;
  const double expected = std::atan2(-std::sin(k) + 3.0 * std::sin(k), std::cos(k) * 4.0 + 2.0);
  EXPECT_NEAR(e.pose.theta, expected, 1e-9);
  // Covariance in theta from wrapped deviations, plus the cell's own variance.
  double var = 0.0;
  for (const auto& [t, w] : {std::pair{-k, 1.0}, std::pair{0.0, 2.0}, std::pair{k, 3.0}}) {
    var += w * (t - expected) * (t - expected);
  }
  EXPECT_NEAR(e.covariance(2, 2), var / 6.0 + k * k / 12.0, 1e-9);
}

TEST(PacketEstimator, MatchesDenseFloodFillOnRandomActivity) {
  const PoseCellGeometry g = ref::smallGeometry();
  std::mt19937 rng(51);
  for (const double fraction : {0.0, 0.05, 0.3}) {
    const ref::DenseVolume dense = ref::randomActivity(g, rng);
    BrickField field;
    ref::toField(dense, field);
    PacketEstimator estimator;
    const PacketEstimate e = estimator.estimate(field, static_cast<float>(fraction));
    const ref::Packet want = ref::estimate(ref::fromField(field), fraction);
    SCOPED_TRACE(testing::Message() << "fraction " << fraction);
    EXPECT_EQ(e.packets, want.packets);
    EXPECT_EQ(e.packet_cells, want.cells);
    EXPECT_NEAR(e.pose.x, want.pose.x, 1e-9);
    EXPECT_NEAR(e.pose.y, want.pose.y, 1e-9);
    EXPECT_NEAR(e.pose.theta, want.pose.theta, 1e-9);
    EXPECT_NEAR(e.confidence, want.confidence, 1e-9);
    EXPECT_TRUE(e.covariance.isApprox(want.covariance, 1e-9));
  }
}

TEST(PacketEstimator, EmptyFieldIsInvalid) {
  BrickField field(wideGeometry());
  PacketEstimator estimator;
  EXPECT_FALSE(estimator.estimate(field, 0.1f).valid);
}

}  // namespace
}  // namespace bioloc::posecell
