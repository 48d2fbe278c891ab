#include "bioloc/core/mcl/odometry_motion_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace bioloc::mcl {
namespace {

constexpr int kSamples = 200000;

// Distinct alphas, so a swapped pair changes the variances.
constexpr OdometryNoise kNoise{0.05, 0.1, 0.15, 0.3};

struct Moments {
  double mean = 0.0;
  double var = 0.0;
  double m4 = 0.0;  // fourth central moment, for the standard error of var
};

Moments momentsOf(const std::vector<double>& v) {
  Moments m;
  for (double x : v) {
    m.mean += x;
  }
  m.mean /= static_cast<double>(v.size());
  for (double x : v) {
    const double d = x - m.mean;
    m.var += d * d;
    m.m4 += d * d * d * d;
  }
  m.var /= static_cast<double>(v.size());
  m.m4 /= static_cast<double>(v.size());
  return m;
}

// Tolerances of five standard errors of the sample statistics.
void expectMean(const Moments& m, double expected_mean, double expected_var) {
  EXPECT_NEAR(m.mean, expected_mean, 5.0 * std::sqrt(expected_var / kSamples) + 1e-12);
}
void expectVariance(const Moments& m, double expected_var) {
  EXPECT_NEAR(m.var, expected_var, 5.0 * std::sqrt((m.m4 - m.var * m.var) / kSamples) + 1e-12);
}

struct Samples {
  std::vector<double> x, y, theta_dev;  // heading as deviation from `theta_ref`, wrapped
};

Samples sampleMotion(const Pose2D& start, const Pose2D& motion, double theta_ref) {
  std::mt19937_64 gen(12345);
  std::normal_distribution<double> normal;
  const OdometryIncrement inc = decomposeOdometry(motion);
  const OdometryNoiseStd sd = odometryNoiseStd(inc, kNoise);
  Samples s;
  for (int i = 0; i < kSamples; ++i) {
    const double n1 = normal(gen);
    const double n2 = normal(gen);
    const double n3 = normal(gen);
    const Pose2D p = applyOdometrySample(start, inc, sd, n1, n2, n3);
    s.x.push_back(p.x);
    s.y.push_back(p.y);
    s.theta_dev.push_back(normalizeAngle(p.theta - theta_ref));
  }
  return s;
}

// Independent statement of the model: heading φ = θ₀ + rot1 + N(0, v1), travel
// T = trans + N(0, vt), final heading φ + rot2 + N(0, v2), all independent. With
// E[cos φ] = cos μ · e^{-v/2} and E[cos² φ] = (1 + cos 2μ · e^{-2v}) / 2 the moments of
// the end point follow in closed form.
struct Analytic {
  double mean_x, mean_y, var_x, var_y, var_theta;
};

Analytic analyticMoments(const Pose2D& start, double rot1, double trans, double v1, double vt,
                         double v2) {
  const double mu = start.theta + rot1;
  const double damp = std::exp(-v1 / 2.0);
  const double e_cos2 = (1.0 + std::cos(2.0 * mu) * std::exp(-2.0 * v1)) / 2.0;
  const double e_sin2 = (1.0 - std::cos(2.0 * mu) * std::exp(-2.0 * v1)) / 2.0;
  const double e_t2 = trans * trans + vt;
  const double mx = trans * std::cos(mu) * damp;
  const double my = trans * std::sin(mu) * damp;
  return {start.x + mx, start.y + my, e_t2 * e_cos2 - mx * mx, e_t2 * e_sin2 - my * my, v1 + v2};
}

TEST(OdometryMotionModel, ForwardMotionMatchesAnalyticMoments) {
  const Pose2D start{1.0, -2.0, 0.7};
  const Pose2D motion{0.8, 0.3, 0.4};
  const double rot1 = std::atan2(0.3, 0.8);
  const double trans = std::hypot(0.8, 0.3);
  const double rot2 = 0.4 - rot1;
  const double v1 = kNoise.alpha1 * rot1 * rot1 + kNoise.alpha2 * trans * trans;
  const double vt = kNoise.alpha3 * trans * trans + kNoise.alpha4 * (rot1 * rot1 + rot2 * rot2);
  const double v2 = kNoise.alpha1 * rot2 * rot2 + kNoise.alpha2 * trans * trans;
  const Analytic a = analyticMoments(start, rot1, trans, v1, vt, v2);

  const double theta_mean = start.theta + 0.4;
  const Samples s = sampleMotion(start, motion, theta_mean);
  const Moments mx = momentsOf(s.x);
  const Moments my = momentsOf(s.y);
  const Moments mt = momentsOf(s.theta_dev);
  expectMean(mx, a.mean_x, a.var_x);
  expectMean(my, a.mean_y, a.var_y);
  expectMean(mt, 0.0, a.var_theta);
  expectVariance(mx, a.var_x);
  expectVariance(my, a.var_y);
  expectVariance(mt, a.var_theta);
}

TEST(OdometryMotionModel, BackwardMotionIsAsNoisyAsForward) {
  // Reversing 0.6 m: rot1 = π, which counts as no rotation for the noise (AMCL).
  const Pose2D start{0.0, 0.0, 0.0};
  const double trans = 0.6;
  const double v1 = kNoise.alpha2 * trans * trans;
  const double vt = kNoise.alpha3 * trans * trans;
  const double v2 = v1;
  const Analytic a = analyticMoments(start, std::numbers::pi, trans, v1, vt, v2);

  const Samples s = sampleMotion(start, {-trans, 0.0, 0.0}, 0.0);
  const Moments mx = momentsOf(s.x);
  const Moments my = momentsOf(s.y);
  const Moments mt = momentsOf(s.theta_dev);
  EXPECT_LT(a.mean_x, 0.0);  // the robot does move backwards
  expectMean(mx, a.mean_x, a.var_x);
  expectMean(my, a.mean_y, a.var_y);
  expectMean(mt, 0.0, a.var_theta);
  expectVariance(mx, a.var_x);
  expectVariance(my, a.var_y);
  expectVariance(mt, a.var_theta);

  const OdometryNoiseStd forward = odometryNoiseStd(decomposeOdometry({trans, 0, 0}), kNoise);
  const OdometryNoiseStd backward = odometryNoiseStd(decomposeOdometry({-trans, 0, 0}), kNoise);
  EXPECT_NEAR(forward.rot1, backward.rot1, 1e-12);
  EXPECT_NEAR(forward.trans, backward.trans, 1e-12);
  EXPECT_NEAR(forward.rot2, backward.rot2, 1e-12);
}

TEST(OdometryMotionModel, InPlaceRotationOnlyJittersPositionThroughAlpha4) {
  const Pose2D start{2.0, 3.0, -1.0};
  const double turn = 0.9;
  const double vt = kNoise.alpha4 * turn * turn;  // rot1 = 0, trans = 0, rot2 = turn
  const double v2 = kNoise.alpha1 * turn * turn;
  const Analytic a = analyticMoments(start, 0.0, 0.0, 0.0, vt, v2);

  const Samples s = sampleMotion(start, {0.0, 0.0, turn}, start.theta + turn);
  const Moments mx = momentsOf(s.x);
  const Moments my = momentsOf(s.y);
  const Moments mt = momentsOf(s.theta_dev);
  expectMean(mx, start.x, a.var_x);
  expectMean(my, start.y, a.var_y);
  expectVariance(mx, a.var_x);
  expectVariance(my, a.var_y);
  expectVariance(mt, a.var_theta);
}

TEST(OdometryMotionModel, TinyTranslationHasNoBearing) {
  const OdometryIncrement tiny = decomposeOdometry({0.005, 0.005, 0.1});
  EXPECT_EQ(tiny.rot1, 0.0);
  EXPECT_NEAR(tiny.trans, std::hypot(0.005, 0.005), 1e-15);
  EXPECT_NEAR(tiny.rot2, 0.1, 1e-15);

  const OdometryIncrement normal = decomposeOdometry({0.02, 0.02, 0.1});
  EXPECT_NEAR(normal.rot1, std::numbers::pi / 4.0, 1e-12);
  EXPECT_NEAR(normal.rot2, 0.1 - std::numbers::pi / 4.0, 1e-12);
}

TEST(OdometryMotionModel, NoiselessSampleReproducesTheMotion) {
  // With zero draws the sample is the odometry itself: start ⊕ motion.
  const Pose2D start{-1.0, 0.5, 2.5};
  for (const Pose2D& motion : {Pose2D{0.4, -0.2, 0.3}, Pose2D{-0.5, 0.1, -2.0}, Pose2D{0, 0, 1}}) {
    const OdometryIncrement inc = decomposeOdometry(motion);
    const Pose2D p = applyOdometrySample(start, inc, odometryNoiseStd(inc, kNoise), 0, 0, 0);
    const Pose2D expected = compose(start, motion);
    EXPECT_NEAR(p.x, expected.x, 1e-12);
    EXPECT_NEAR(p.y, expected.y, 1e-12);
    EXPECT_NEAR(normalizeAngle(p.theta - expected.theta), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace bioloc::mcl
