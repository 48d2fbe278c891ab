#include "bioloc/core/mcl/likelihood_field_model.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "bioloc/core/error.hpp"

namespace bioloc::mcl {

namespace {

// Products are renormalised below this, so no factor in [0, 1] can underflow them.
constexpr double kRenormalizeBelow = 1e-150;

}  // namespace

LikelihoodFieldModel::LikelihoodFieldModel(SharedLikelihoodGrid field,
                                           const LikelihoodFieldSettings& settings)
    : field_(std::move(field)), settings_(settings) {}

std::size_t LikelihoodFieldModel::setScan(const LaserScan& scan) {
  endpoint_x_.clear();
  endpoint_y_.clear();
  const std::size_t valid = scan.validCount();
  if (valid == 0) {
    return 0;
  }
  if (!std::isfinite(scan.range_max) || scan.range_max <= 0.0) {
    throw InputError("laser scan at t=" + std::to_string(scan.stamp),
                     "range_max must be positive and finite for the z_rand term, got " +
                         std::to_string(scan.range_max));
  }
  z_rand_term_ = settings_.z_rand / scan.range_max;

  const std::size_t wanted = valid < settings_.max_beams ? valid : settings_.max_beams;
  endpoint_x_.reserve(wanted);
  endpoint_y_.reserve(wanted);
  const double cells_per_metre = 1.0 / field_->geometry().resolution;
  sensor_x_ = scan.sensor_offset.x * cells_per_metre;
  sensor_y_ = scan.sensor_offset.y * cells_per_metre;
  // Beam j of the selection is valid beam ⌊j·valid/wanted⌋: evenly spaced over the
  // usable beams, so dropouts do not thin the scan as AMCL's fixed stride does.
  std::size_t valid_seen = 0;
  std::size_t next_pick = 0;
  for (std::size_t i = 0; i < scan.ranges.size() && endpoint_x_.size() < wanted; ++i) {
    if (!scan.isValid(i)) {
      continue;
    }
    if (valid_seen == next_pick) {
      const double r = scan.ranges[i];
      const double a = scan.angle(i);
      const Pose2D end = compose(scan.sensor_offset, {r * std::cos(a), r * std::sin(a), 0.0});
      endpoint_x_.push_back(end.x * cells_per_metre);
      endpoint_y_.push_back(end.y * cells_per_metre);
      next_pick = (endpoint_x_.size() * valid) / wanted;
    }
    ++valid_seen;
  }
  return endpoint_x_.size();
}

template <typename Sink>
void LikelihoodFieldModel::forEachBeam(const Pose2D& pose, Sink&& sink) const {
  // Everything in grid cells, so a beam costs two multiply-adds, a bounds test and one
  // read: the same cell as LikelihoodGrid::atWorld, without its divisions and floors.
  const GridGeometry& g = field_->geometry();
  const double inv_res = 1.0 / g.resolution;
  const double gx = (pose.x - g.origin_x) * inv_res;
  const double gy = (pose.y - g.origin_y) * inv_res;
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const double width = g.width;
  const double height = g.height;
  const float* cells = field_->values.cells.data();
  const double outside = field_->outside_value;
  const std::size_t n = endpoint_x_.size();
  for (std::size_t j = 0; j < n; ++j) {
    const double x = gx + c * endpoint_x_[j] - s * endpoint_y_[j];
    const double y = gy + s * endpoint_x_[j] + c * endpoint_y_[j];
    // Written so that NaN also counts as off the map.
    const bool inside = x >= 0.0 && y >= 0.0 && x < width && y < height;
    const double field =
        inside ? cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) +
                       static_cast<std::size_t>(x)]
               : outside;
    sink(settings_.z_hit * field + z_rand_term_);
  }
}

double LikelihoodFieldModel::logLikelihood(const Pose2D& pose) const {
  if (settings_.form == MclSensorModel::AmclCube) {
    double p = 1.0;
    forEachBeam(pose, [&](double pz) { p += pz * pz * pz; });
    return std::log(p);
  }
  // The product of 60 small factors can underflow a double, so its binary exponent is
  // carried separately whenever it gets small: exact, and one logarithm per particle
  // instead of one per beam.
  double mantissa = 1.0;
  long exponent = 0;
  forEachBeam(pose, [&](double pz) {
    int e = 0;
    if (pz < kRenormalizeBelow) {
      pz = std::frexp(pz, &e);
      exponent += e;
    }
    mantissa *= pz;
    if (mantissa < kRenormalizeBelow) {
      mantissa = std::frexp(mantissa, &e);
      exponent += e;
    }
  });
  if (mantissa <= 0.0) {
    return -std::numeric_limits<double>::infinity();
  }
  return std::log(mantissa) + static_cast<double>(exponent) * std::numbers::ln2;
}

void LikelihoodFieldModel::beamLikelihoods(const Pose2D& pose, std::vector<double>& out) const {
  out.clear();
  forEachBeam(pose, [&](double pz) { out.push_back(pz); });
}

std::size_t LikelihoodFieldModel::beamsThroughWalls(const Pose2D& pose, double margin) const {
  const GridGeometry& g = field_->geometry();
  const double gx = (pose.x - g.origin_x) / g.resolution;
  const double gy = (pose.y - g.origin_y) / g.resolution;
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const double margin_cells = margin / g.resolution;
  const float* cells = field_->values.cells.data();
  const auto occupied = [&](double x, double y) {
    const bool inside = x >= 0.0 && y >= 0.0 && x < g.width && y < g.height;
    return inside && cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) +
                           static_cast<std::size_t>(x)] >= 1.0f;
  };
  const double ox = gx + c * sensor_x_ - s * sensor_y_;
  const double oy = gy + s * sensor_x_ + c * sensor_y_;
  std::size_t through = 0;
  for (std::size_t j = 0; j < endpoint_x_.size(); ++j) {
    const double dx = gx + c * endpoint_x_[j] - s * endpoint_y_[j] - ox;
    const double dy = gy + s * endpoint_x_[j] + c * endpoint_y_[j] - oy;
    const double length = std::hypot(dx, dy);
    // Half-cell steps, so a ray cannot step over a wall one cell thick.
    const double reach = length - margin_cells;
    const double step = 0.5;
    for (double t = step; t < reach; t += step) {
      if (occupied(ox + dx * t / length, oy + dy * t / length)) {
        ++through;
        break;
      }
    }
  }
  return through;
}

}  // namespace bioloc::mcl
