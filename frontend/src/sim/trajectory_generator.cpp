#include "bioloc/frontend/sim/trajectory_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "bioloc/core/error.hpp"

namespace bioloc::sim {
namespace {

constexpr double kGoalTolerance = 0.15;  // m: a goal counts as reached this close
constexpr int kProgressWindow = 30;      // route points searched ahead for the closest one
constexpr double kMaxBlockedSeconds = 10.0;
constexpr double kMinLookahead = 0.15;  // m: about one planner step ahead
constexpr int kGoalCandidates = 8;
constexpr std::size_t kVisitedEvery = 100;  // ticks between remembered positions

void validate(const TrajectoryParams& p) {
  const MotionParams& m = p.motion;
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(p.duration)) throw ConfigError("trajectory duration must be > 0 s");
  if (!positive(m.control_rate) || !positive(m.max_cruise_speed) || !positive(m.max_turn_rate) ||
      !positive(m.acceleration) || !positive(m.fast_start_acceleration) ||
      !positive(m.deceleration) || !positive(m.turn_acceleration) || !positive(m.lookahead) ||
      !positive(m.heading_gain) || !positive(m.max_driving_heading_error)) {
    throw ConfigError("motion limits, rates and gains must be > 0");
  }
  if (m.min_cruise_speed < 0.0 || m.min_cruise_speed > m.max_cruise_speed) {
    throw ConfigError("cruise speeds need 0 <= min <= max");
  }
  if (m.min_pause < 0.0 || m.min_pause > m.max_pause || m.pause_rate < 0.0 ||
      m.goal_pause_probability < 0.0 || m.goal_pause_probability > 1.0) {
    throw ConfigError("pause settings need 0 <= min <= max, rate >= 0, probability in [0, 1]");
  }
  if (m.safety_clearance < m.robot_radius) {
    throw ConfigError("safety clearance must be at least the robot radius");
  }
  double previous = 0.0;
  for (const KidnapSpec& k : p.kidnaps) {
    if (!(k.stamp > previous) || !(k.stamp < p.duration) || k.min_distance < 0.0 ||
        k.min_distance > k.max_distance) {
      throw ConfigError("kidnaps need increasing times inside (0, duration) and 0 <= min <= max");
    }
    previous = k.stamp;
  }
}

double distance(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Moves `value` towards `target` by at most up (when rising) or down (when falling).
double approach(double value, double target, double up, double down) {
  return value + std::clamp(target - value, -down, up);
}

// Drives the robot tick by tick; owns the state between ticks.
class Driver {
 public:
  Driver(const World& world, const TrajectoryParams& params, SimRandom& rng)
      : world_(world),
        params_(params),
        m_(params.motion),
        rng_(rng),
        planner_(world, params.planner),
        dt_(1.0 / m_.control_rate) {}

  TruePath run(TrajectoryStats& stats) {
    const Point2 start = planner_.randomPoint(rng_);
    pose_ = {start.x, start.y, 0.0};
    newRoute();
    const Point2 ahead = lookaheadPoint();
    if (distance(ahead, start) > 1e-9)
      pose_.theta = std::atan2(ahead.y - start.y, ahead.x - start.x);

    const auto ticks = static_cast<std::size_t>(std::llround(params_.duration * m_.control_rate));
    std::vector<PathSample> samples;
    samples.reserve(ticks + 1);
    std::vector<Teleport> teleports;
    std::size_t next_kidnap = 0;
    double blocked_since = -1.0;
    for (std::size_t k = 0; k <= ticks; ++k) {
      const double t = static_cast<double>(k) / m_.control_rate;
      if (next_kidnap < params_.kidnaps.size() && t >= params_.kidnaps[next_kidnap].stamp - 1e-9) {
        teleports.push_back(kidnap(t, params_.kidnaps[next_kidnap++]));
      }
      if (k == ticks) {
        samples.push_back({t, pose_, wheel_pose_, 0.0, 0.0});
        break;
      }
      double v_target = 0.0;
      double w_target = 0.0;
      decide(t, v_target, w_target, stats);
      const double accel = fast_start_ ? m_.fast_start_acceleration : m_.acceleration;
      double v = approach(v_, v_target, accel * dt_, m_.deceleration * dt_);
      const double w =
          approach(w_, w_target, m_.turn_acceleration * dt_, m_.turn_acceleration * dt_);
      const Pose2D next = integrateUnicycle(pose_, v, w, dt_);
      if (v != 0.0 && world_.clearance(next.x, next.y) < m_.safety_clearance) {
        v = 0.0;  // turning on the spot cannot hit anything
        ++stats.emergency_stops;
        lookahead_scale_ = std::max(0.1, 0.9 * lookahead_scale_);
        if (blocked_since < 0.0) blocked_since = t;
        if (t - blocked_since > kMaxBlockedSeconds) {
          throw std::runtime_error("simulator: the robot is stuck at (" + std::to_string(pose_.x) +
                                   ", " + std::to_string(pose_.y) + ") in world '" + world_.name() +
                                   "'");
        }
      } else {
        blocked_since = -1.0;
        lookahead_scale_ = std::min(1.0, lookahead_scale_ + 0.5 * dt_);
      }
      if (fast_start_ && v >= cruise_ - 1e-12) fast_start_ = false;
      v_ = v;
      w_ = w;
      samples.push_back({t, pose_, wheel_pose_, v_, w_});
      if (k % kVisitedEvery == 0) visited_.push_back(position());
      pose_ = integrateUnicycle(pose_, v_, w_, dt_);
      wheel_pose_ = integrateUnicycle(wheel_pose_, v_, w_, dt_);
    }
    return TruePath(m_.control_rate, std::move(samples), std::move(teleports));
  }

 private:
  enum class Mode { Driving, Braking, Waiting };

  [[nodiscard]] Point2 position() const { return {pose_.x, pose_.y}; }

  // Like an operator exploring the place: of a few random goals far enough away, the one
  // farthest from everywhere the robot has been.
  [[nodiscard]] Point2 chooseGoal() {
    Point2 best = planner_.randomPoint(rng_);
    double best_novelty = -1.0;
    for (int c = 0; c < kGoalCandidates; ++c) {
      const auto goal = planner_.randomPointAtDistance(
          position(), m_.min_goal_distance, std::numeric_limits<double>::infinity(), rng_);
      if (!goal) break;
      double novelty = std::numeric_limits<double>::infinity();
      for (const Point2& seen : visited_) novelty = std::min(novelty, distance(seen, *goal));
      if (novelty > best_novelty) {
        best_novelty = novelty;
        best = *goal;
      }
    }
    return best;
  }

  void newRoute() {
    route_ = planner_.plan(position(), chooseGoal());
    remaining_.assign(route_.size(), 0.0);
    for (std::size_t i = route_.size() - 1; i-- > 0;) {
      remaining_[i] = remaining_[i + 1] + distance(route_[i], route_[i + 1]);
    }
    progress_ = 0;
    cruise_ = rng_.uniform(m_.min_cruise_speed, m_.max_cruise_speed);
    pause_at_goal_ = rng_.bernoulli(m_.goal_pause_probability);
  }

  void advanceProgress() {
    const std::size_t last = std::min(route_.size() - 1, progress_ + kProgressWindow);
    double best = distance(route_[progress_], position());
    for (std::size_t i = progress_ + 1; i <= last; ++i) {
      const double d = distance(route_[i], position());
      if (d < best) {
        best = d;
        progress_ = i;
      }
    }
  }

  // Pure pursuit cuts corners by about the look-ahead, so it shrinks where walls are near
  // (door jambs, corridor corners) and after a blocked step; the route itself keeps the
  // planner's clearance.
  [[nodiscard]] double lookahead() const {
    const double near_walls = 2.0 * (world_.clearance(pose_.x, pose_.y) - m_.safety_clearance);
    return std::max(kMinLookahead, std::min(m_.lookahead, near_walls) * lookahead_scale_);
  }

  [[nodiscard]] Point2 lookaheadPoint() const {
    const double reach = lookahead();
    for (std::size_t i = progress_; i < route_.size(); ++i) {
      if (distance(route_[i], position()) >= reach) return route_[i];
    }
    return route_.back();
  }

  void startPause() {
    mode_ = Mode::Braking;
    pause_seconds_ = rng_.uniform(m_.min_pause, m_.max_pause);
  }

  // Chooses the (v, w) the robot aims for on this tick.
  void decide(double t, double& v_target, double& w_target, TrajectoryStats& stats) {
    if (mode_ == Mode::Waiting) {
      if (t < wait_until_) return;
      mode_ = Mode::Driving;
      fast_start_ = true;
    }
    advanceProgress();
    double remaining = remaining_[progress_] + distance(route_[progress_], position());
    if (mode_ == Mode::Driving && remaining < (pause_at_goal_ ? kGoalTolerance : m_.lookahead)) {
      ++stats.goals;
      const bool pause = pause_at_goal_;
      newRoute();
      advanceProgress();
      remaining = remaining_[progress_] + distance(route_[progress_], position());
      if (pause) startPause();
    }
    if (mode_ == Mode::Driving && rng_.bernoulli(m_.pause_rate * dt_)) startPause();
    if (mode_ == Mode::Braking && v_ == 0.0 && w_ == 0.0) {
      mode_ = Mode::Waiting;
      wait_until_ = t + pause_seconds_;
      ++stats.pauses;
      return;
    }

    const Point2 target = lookaheadPoint();
    const double error =
        normalizeAngle(std::atan2(target.y - pose_.y, target.x - pose_.x) - pose_.theta);
    w_target = std::clamp(m_.heading_gain * error, -m_.max_turn_rate, m_.max_turn_rate);
    if (mode_ == Mode::Braking) {
      // Keep following the route while slowing down; the turn fades out with the speed so
      // that the robot comes to rest.
      w_target *= std::clamp(v_ / std::max(cruise_, 1e-3), 0.0, 1.0);
      return;
    }
    if (std::abs(error) < m_.max_driving_heading_error) {
      const double c = std::cos(error);
      v_target = cruise_ * c * c;
      if (pause_at_goal_)
        v_target = std::min(v_target, std::sqrt(2.0 * m_.deceleration * remaining));
    }
  }

  Teleport kidnap(double t, const KidnapSpec& spec) {
    const Pose2D from = pose_;
    const auto to =
        planner_.randomPointAtDistance(position(), spec.min_distance, spec.max_distance, rng_);
    if (!to) {
      throw ConfigError("no free pose " + std::to_string(spec.min_distance) + ".." +
                        std::to_string(spec.max_distance) + " m from the robot for the kidnap at " +
                        std::to_string(t) + " s");
    }
    pose_ = {to->x, to->y, rng_.uniform(-std::numbers::pi, std::numbers::pi)};
    // Carried away: the robot is put down at rest and starts again, fast, on a new route.
    v_ = 0.0;
    w_ = 0.0;
    mode_ = Mode::Driving;
    fast_start_ = true;
    newRoute();
    return {t, from, pose_};
  }

  const World& world_;
  const TrajectoryParams& params_;
  const MotionParams& m_;
  SimRandom& rng_;
  PathPlanner planner_;
  double dt_;

  Pose2D pose_;
  Pose2D wheel_pose_;  // the odometry frame starts at the origin
  double v_ = 0.0;
  double w_ = 0.0;
  Mode mode_ = Mode::Driving;
  bool fast_start_ = true;
  bool pause_at_goal_ = false;
  double lookahead_scale_ = 1.0;  // < 1 for a while after a blocked step
  double cruise_ = 0.0;
  double pause_seconds_ = 0.0;
  double wait_until_ = 0.0;
  std::vector<Point2> visited_;  // where the robot has been, once a second or so
  std::vector<Point2> route_;
  std::vector<double> remaining_;  // route length from each point to the end
  std::size_t progress_ = 0;
};

}  // namespace

TruePath generateTrajectory(const World& world, const TrajectoryParams& params, SimRandom& rng,
                            TrajectoryStats* stats) {
  validate(params);
  TrajectoryStats local;
  Driver driver(world, params, rng);
  TruePath path = driver.run(local);
  if (stats) *stats = local;
  return path;
}

}  // namespace bioloc::sim
