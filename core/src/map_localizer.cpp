#include "bioloc/core/map_localizer.hpp"

#include <string>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/core/fit_curvature.hpp"
#include "bioloc/core/likelihood_grid_builder.hpp"
#include "bioloc/core/mcl/mcl_localizer.hpp"
#include "bioloc/core/obstacle_surface.hpp"
#include "bioloc/core/pose_covariance.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"

namespace bioloc {
namespace {

std::unique_ptr<MclLocalizer> makeMcl(const MclParams& p, const OccupancyGrid& map,
                                      SharedLikelihoodGrid& field) {
  validateMclParams(p);
  field = shareGrid(
      buildLikelihoodField(map, {p.sigma_hit, p.likelihood_max_dist, p.field_from_surfaces}));
  return std::make_unique<MclLocalizer>(field, map.freeMask(), p);
}

std::unique_ptr<PoseCellLocalizer> makePoseCells(const PoseCellSetup& p, const OccupancyGrid& map,
                                                 SharedLikelihoodGrid& field) {
  validate(p);
  // The refinement always reads the smooth field; the observation reads it too unless
  // the paper's occupancy 2x2-max grid or a wider field is asked for (or the map is too
  // coarse for the refinement's: observationFieldSigma()). One grid, shared, on the
  // bundled 0.05 m maps.
  // Both fields measure distances to the same sites: with from_surfaces the obstacles'
  // surface, found once here rather than once per field.
  const OccupancyGrid surface = p.field.from_surfaces ? obstacleSurface(map) : OccupancyGrid{};
  const OccupancyGrid& sites = p.field.from_surfaces ? surface : map;
  field = shareGrid(buildLikelihoodField(sites, {p.field.sigma, p.field.max_distance, false}));
  SharedLikelihoodGrid observation = field;
  const double observation_sigma = observationFieldSigma(p, map.geometry().resolution);
  if (p.observation == PoseCellObservation::OccupancyMax) {
    observation = shareGrid(buildOccupancyMaxGrid(map));
  } else if (observation_sigma != p.field.sigma) {
    observation =
        shareGrid(buildLikelihoodField(sites, {observation_sigma, p.field.max_distance, false}));
  }
  return std::make_unique<PoseCellLocalizer>(std::move(observation), field, map.freeMask(),
                                             p.network);
}

}  // namespace

LocalizationMethod parseLocalizationMethod(std::string_view name) {
  if (name == "posecell") return LocalizationMethod::PoseCell;
  if (name == "mcl") return LocalizationMethod::Mcl;
  std::string message = "unknown method '";
  message += name;
  message += "' (expected posecell or mcl)";
  throw ConfigError(message);
}

std::string_view methodName(LocalizationMethod method) {
  return method == LocalizationMethod::PoseCell ? "posecell" : "mcl";
}

MapLocalizer::MapLocalizer(LocalizationMethod method, const LocalizationConfig& config,
                           const OccupancyGrid& map)
    : method_(method),
      covariance_temperature_(config.status.covariance_temperature),
      odometry_noise_{config.status.odometry_xy_noise, config.status.odometry_yaw_noise},
      monitor_(config.status) {
  validate(config.status);
  SharedLikelihoodGrid field;
  if (method == LocalizationMethod::Mcl) {
    auto engine = makeMcl(config.mcl, map, field);
    mcl_ = engine.get();
    engine_ = std::move(engine);
    gate_ = config.mcl.gate;
  } else {
    auto engine = makePoseCells(config.posecell, map, field);
    posecell_ = engine.get();
    engine_ = std::move(engine);
    gate_ = config.posecell.gate;
  }
  const LikelihoodFieldParams fit_field =
      method == LocalizationMethod::Mcl
          ? LikelihoodFieldParams{config.mcl.sigma_hit, config.mcl.likelihood_max_dist}
          : config.posecell.field;
  field_ = field;
  fit_ = std::make_unique<ScanFit>(std::move(field), fit_field.sigma, fit_field.max_distance,
                                   config.status.inlier_distance, config.status.fit_beams);
  last_ = engine_->estimate();
}

MapLocalizer::~MapLocalizer() = default;

void MapLocalizer::initializeGlobal() {
  engine_->initializeGlobal();
  initialized_ = true;
  monitor_.restart();
  last_ = unsettledEstimate();
}

void MapLocalizer::initializeGaussian(const Pose2D& mean, double sigma_xy, double sigma_theta) {
  engine_->initializeGaussian(mean, sigma_xy, sigma_theta);
  initialized_ = true;
  monitor_.startTracking(mean);
  last_ = engine_->estimate();
  last_.status = LocalizationStatus::Tracking;
}

PoseEstimate MapLocalizer::update(const Pose2D& motion, const LaserScan& scan) {
  if (!initialized_) initializeGlobal();  // the engines would start globally on their own
  PoseEstimate estimate = engine_->update(motion, scan);
  if (engine_->reinitializations() != reinitializations_seen_) {
    reinitializations_seen_ = engine_->reinitializations();
    monitor_.restart();
  }
  const double fit = (*fit_)(estimate.pose, scan);
  // The engine's hypotheses as it raised them (before the monitor merges them).
  estimate.covariance = poseCovariance(
      fitCurvature(*field_, estimate.pose, fit_->endpointsX(), fit_->endpointsY()),
      covariance_temperature_, estimate.pose, estimate.hypotheses, field_->geometry().resolution);
  monitor_.assess(estimate, motion, fit);
  last_ = estimate;
  return estimate;
}

PoseEstimate MapLocalizer::unsettledEstimate() const {
  PoseEstimate estimate = engine_->estimate();
  estimate.status = LocalizationStatus::Initializing;
  estimate.hypotheses.clear();
  return estimate;
}

PoseEstimate MapLocalizer::estimate() const { return last_; }

std::size_t MapLocalizer::reinitializations() const { return engine_->reinitializations(); }

std::unique_ptr<MapLocalizer> makeLocalizer(LocalizationMethod method,
                                            const LocalizationConfig& config,
                                            const OccupancyGrid& map) {
  return std::make_unique<MapLocalizer>(method, config, map);
}

}  // namespace bioloc
