#include "bioloc/core/map_localizer.hpp"

#include <string>
#include <utility>

#include "bioloc/core/error.hpp"
#include "bioloc/core/likelihood_grid_builder.hpp"
#include "bioloc/core/mcl/mcl_localizer.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"

namespace bioloc {
namespace {

std::unique_ptr<MclLocalizer> makeMcl(const MclParams& p, const OccupancyGrid& map) {
  validateMclParams(p);
  SharedLikelihoodGrid field =
      shareGrid(buildLikelihoodField(map, {p.sigma_hit, p.likelihood_max_dist}));
  return std::make_unique<MclLocalizer>(std::move(field), map.freeMask(), p);
}

std::unique_ptr<PoseCellLocalizer> makePoseCells(const PoseCellSetup& p, const OccupancyGrid& map) {
  validate(p);
  // The refinement always reads the smooth field; the observation reads it too unless
  // the paper's occupancy 2x2-max grid is asked for. One grid, shared, in the default.
  SharedLikelihoodGrid field = shareGrid(buildLikelihoodField(map, p.field));
  SharedLikelihoodGrid observation = p.observation == PoseCellObservation::OccupancyMax
                                         ? shareGrid(buildOccupancyMaxGrid(map))
                                         : field;
  return std::make_unique<PoseCellLocalizer>(std::move(observation), std::move(field),
                                             map.freeMask(), p.network);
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
    : method_(method) {
  if (method == LocalizationMethod::Mcl) {
    auto engine = makeMcl(config.mcl, map);
    mcl_ = engine.get();
    engine_ = std::move(engine);
    gate_ = config.mcl.gate;
  } else {
    auto engine = makePoseCells(config.posecell, map);
    posecell_ = engine.get();
    engine_ = std::move(engine);
    gate_ = config.posecell.gate;
  }
}

MapLocalizer::~MapLocalizer() = default;

void MapLocalizer::initializeGlobal() {
  engine_->initializeGlobal();
  initialized_ = true;
}

void MapLocalizer::initializeGaussian(const Pose2D& mean, double sigma_xy, double sigma_theta) {
  engine_->initializeGaussian(mean, sigma_xy, sigma_theta);
  initialized_ = true;
}

PoseEstimate MapLocalizer::update(const Pose2D& motion, const LaserScan& scan) {
  initialized_ = true;  // the engines start globally on their own
  return engine_->update(motion, scan);
}

PoseEstimate MapLocalizer::estimate() const { return engine_->estimate(); }

std::size_t MapLocalizer::reinitializations() const { return engine_->reinitializations(); }

std::unique_ptr<MapLocalizer> makeLocalizer(LocalizationMethod method,
                                            const LocalizationConfig& config,
                                            const OccupancyGrid& map) {
  return std::make_unique<MapLocalizer>(method, config, map);
}

}  // namespace bioloc
