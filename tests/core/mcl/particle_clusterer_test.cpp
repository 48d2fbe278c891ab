#include "bioloc/core/mcl/particle_clusterer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace bioloc::mcl {
namespace {

struct WeightedSet {
  std::vector<Pose2D> poses;
  std::vector<double> weights;
};

// Appends `n` particles uniformly inside a box around `centre`, together weighing `mass`.
void addGroup(WeightedSet& s, const Pose2D& centre, double half_xy, double half_theta,
              std::size_t n, double mass, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> w(0.5, 1.5);
  std::vector<double> raw;
  for (std::size_t i = 0; i < n; ++i) {
    s.poses.push_back({centre.x + half_xy * u(gen), centre.y + half_xy * u(gen),
                       normalizeAngle(centre.theta + half_theta * u(gen))});
    raw.push_back(w(gen));
  }
  double total = 0.0;
  for (double r : raw) {
    total += r;
  }
  for (double r : raw) {
    s.weights.push_back(mass * r / total);
  }
}

// Brute-force weighted statistics of particles [begin, end).
PoseEstimate referenceStats(const WeightedSet& s, std::size_t begin, std::size_t end) {
  double w = 0, x = 0, y = 0, c = 0, sn = 0;
  for (std::size_t i = begin; i < end; ++i) {
    w += s.weights[i];
    x += s.weights[i] * s.poses[i].x;
    y += s.weights[i] * s.poses[i].y;
    c += s.weights[i] * std::cos(s.poses[i].theta);
    sn += s.weights[i] * std::sin(s.poses[i].theta);
  }
  PoseEstimate e;
  e.pose = {x / w, y / w, std::atan2(sn, c)};
  e.covariance.setZero();
  for (std::size_t i = begin; i < end; ++i) {
    const double d[3] = {s.poses[i].x - e.pose.x, s.poses[i].y - e.pose.y,
                         normalizeAngle(s.poses[i].theta - e.pose.theta)};
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) {
        e.covariance(r, k) += s.weights[i] * d[r] * d[k] / w;
      }
    }
  }
  e.confidence = w;
  return e;
}

TEST(ParticleClusterer, PicksTheHeaviestClusterAndItsWeightedStatistics) {
  WeightedSet s;
  addGroup(s, {1.0, 1.0, 0.5}, 0.4, 0.3, 300, 0.35, 1);
  // The heavier group straddles θ = ±π: a naive mean of θ would give about 0.
  addGroup(s, {6.0, 4.0, std::numbers::pi}, 0.3, 0.25, 150, 0.65, 2);
  ParticleClusterer clusterer(1000);
  const PoseEstimate e = clusterer.heaviestCluster(s.poses, s.weights);
  const PoseEstimate ref = referenceStats(s, 300, 450);
  EXPECT_EQ(clusterer.clusterCount(), 2u);
  EXPECT_NEAR(e.pose.x, ref.pose.x, 1e-12);
  EXPECT_NEAR(e.pose.y, ref.pose.y, 1e-12);
  EXPECT_NEAR(normalizeAngle(e.pose.theta - ref.pose.theta), 0.0, 1e-12);
  EXPECT_GT(std::abs(e.pose.theta), 2.8);
  EXPECT_NEAR(e.confidence, 0.65, 1e-12);
  EXPECT_TRUE(e.covariance.isApprox(ref.covariance, 1e-10));
  EXPECT_LT(e.covariance(2, 2), 0.25 * 0.25);  // wrapped deviations, not ±π jumps
}

TEST(ParticleClusterer, ListsEveryClusterHeaviestFirstWithItsOwnStatistics) {
  WeightedSet s;
  addGroup(s, {1.0, 1.0, 0.5}, 0.4, 0.3, 300, 0.35, 1);
  addGroup(s, {6.0, 4.0, std::numbers::pi}, 0.3, 0.25, 150, 0.45, 2);
  addGroup(s, {3.0, 7.0, -1.0}, 0.3, 0.2, 100, 0.2, 3);
  ParticleClusterer clusterer(1000);
  const PoseEstimate e = clusterer.heaviestCluster(s.poses, s.weights);
  ASSERT_EQ(e.hypotheses.size(), 3u);
  const std::size_t begin[3] = {300, 0, 450};
  const std::size_t end[3] = {450, 300, 550};
  const double share[3] = {0.45, 0.35, 0.2};
  for (std::size_t r = 0; r < 3; ++r) {
    const PoseEstimate ref = referenceStats(s, begin[r], end[r]);
    EXPECT_NEAR(e.hypotheses[r].pose.x, ref.pose.x, 1e-12) << "rank " << r;
    EXPECT_NEAR(e.hypotheses[r].pose.y, ref.pose.y, 1e-12) << "rank " << r;
    EXPECT_NEAR(normalizeAngle(e.hypotheses[r].pose.theta - ref.pose.theta), 0.0, 1e-12);
    EXPECT_NEAR(e.hypotheses[r].weight, share[r], 1e-12) << "rank " << r;
    EXPECT_TRUE(e.hypotheses[r].covariance.isApprox(ref.covariance, 1e-10)) << "rank " << r;
  }
  // The estimate itself is the heaviest hypothesis.
  EXPECT_EQ(e.pose.x, e.hypotheses[0].pose.x);
  EXPECT_EQ(e.confidence, e.hypotheses[0].weight);
}

TEST(ParticleClusterer, ListsAtMostTheReportedNumberOfClusters) {
  WeightedSet s;
  for (std::size_t k = 0; k < HypothesisList::kCapacity + 4; ++k) {
    addGroup(s, {2.0 * static_cast<double>(k), 0.0, 0.0}, 0.1, 0.1, 10,
             1.0 + static_cast<double>(k), static_cast<unsigned>(k + 10));
  }
  ParticleClusterer clusterer(1000);
  const PoseEstimate e = clusterer.heaviestCluster(s.poses, s.weights);
  EXPECT_EQ(clusterer.clusterCount(), HypothesisList::kCapacity + 4);
  ASSERT_EQ(e.hypotheses.size(), HypothesisList::kCapacity);
  for (std::size_t r = 1; r < e.hypotheses.size(); ++r) {
    EXPECT_GT(e.hypotheses[r - 1].weight, e.hypotheses[r].weight);
  }
  EXPECT_GT(e.hypotheses.back().pose.x, 7.0);  // the light groups near x = 0 are dropped
}

TEST(ParticleClusterer, DiagonalNeighboursChainButAGapSeparates) {
  // Bins (0,0), (1,1), (2,2) touch diagonally: one cluster. (4,4) is two bins away.
  WeightedSet s;
  for (double v : {0.25, 0.75, 1.25}) {
    s.poses.push_back({v, v, 0.05});
    s.weights.push_back(1.0);
  }
  s.poses.push_back({2.25, 2.25, 0.05});
  s.weights.push_back(2.5);
  ParticleClusterer clusterer(16);
  const PoseEstimate e = clusterer.heaviestCluster(s.poses, s.weights);
  EXPECT_EQ(clusterer.clusterCount(), 2u);
  EXPECT_NEAR(e.pose.x, 0.75, 1e-12);  // 3.0 beats 2.5
  EXPECT_NEAR(e.confidence, 3.0 / 5.5, 1e-12);
}

TEST(ParticleClusterer, HeadingBinsWrapAroundForConnectivity) {
  // Headings just either side of ±π sit in bins 35 and 0, which are neighbours.
  WeightedSet s;
  s.poses = {{0.1, 0.1, std::numbers::pi - 0.01}, {0.1, 0.1, -std::numbers::pi + 0.01}};
  s.weights = {1.0, 1.0};
  ParticleClusterer clusterer(4);
  const PoseEstimate e = clusterer.heaviestCluster(s.poses, s.weights);
  EXPECT_EQ(clusterer.clusterCount(), 1u);
  EXPECT_NEAR(e.confidence, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(e.pose.theta), std::numbers::pi, 1e-9);
}

TEST(ParticleClusterer, ZeroWeightsFallBackToEqualWeights) {
  WeightedSet s;
  s.poses = {{0.1, 0.1, 0.0}, {0.2, 0.3, 0.0}, {5.0, 5.0, 0.0}};
  s.weights = {0.0, 0.0, 0.0};
  ParticleClusterer clusterer(4);
  const PoseEstimate e = clusterer.heaviestCluster(s.poses, s.weights);
  EXPECT_NEAR(e.pose.x, 0.15, 1e-12);
  EXPECT_NEAR(e.confidence, 2.0 / 3.0, 1e-12);
}

}  // namespace
}  // namespace bioloc::mcl
