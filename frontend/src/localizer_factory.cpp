#include "bioloc/frontend/localizer_factory.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/core/mcl/mcl_localizer.hpp"
#include "bioloc/frontend/landmark_mapping.hpp"
#include "bioloc/frontend/landmarks/corner_extractor.hpp"
#include "bioloc/maps/likelihood_grid_builder.hpp"

namespace bioloc {
namespace {

void makeMcl(const OccupancyGrid& map, const MclParams& p, OwnedLocalizer& s) {
  s.field = buildLikelihoodField(map, {p.sigma_hit, p.likelihood_max_dist});
  s.localizer = std::make_unique<MclLocalizer>(s.field, s.free_mask, p);
  s.gate = {p.update_min_d, p.update_min_a};
}

void attachViewCells(PoseCellLocalizer& localizer, const std::filesystem::path& landmarks,
                     const ViewCellParams& params) {
  const std::vector<StoredViewCell> cells = readLandmarksFile(landmarks);
  std::shared_ptr<ViewCells> store;
  try {
    store = makeViewCellStore(cells, params);
  } catch (const std::invalid_argument& e) {
    // e.g. more corners per cell than this configuration's max_corners allows
    throw InputError(landmarks.string(), e.what());
  }
  localizer.attachViewCells(std::make_unique<ViewCellRelocalizer>(
      std::move(store), std::make_shared<CornerExtractor>(params), params));
}

void makePoseCells(const OccupancyGrid& map, const PoseCellSetup& p,
                   const std::optional<std::filesystem::path>& landmarks, OwnedLocalizer& s) {
  s.field = buildLikelihoodField(map, p.field);
  const LikelihoodGrid* observation = &s.field;
  if (p.observation == PoseCellObservation::OccupancyMax) {
    s.observation = buildOccupancyMaxGrid(map);
    observation = &s.observation;
  }
  auto localizer =
      std::make_unique<PoseCellLocalizer>(*observation, s.field, s.free_mask, p.network);
  if (landmarks && p.viewcells.enabled) attachViewCells(*localizer, *landmarks, p.viewcells);
  s.posecell = localizer.get();
  s.localizer = std::move(localizer);
  s.gate = p.gate;
}

}  // namespace

LocalizationMethod parseLocalizationMethod(const std::string& name) {
  if (name == "posecell") return LocalizationMethod::PoseCell;
  if (name == "mcl") return LocalizationMethod::Mcl;
  throw ConfigError("unknown method '" + name + "' (expected posecell or mcl)");
}

std::unique_ptr<OwnedLocalizer> makeLocalizer(
    const OccupancyGrid& map, LocalizationMethod method, const LocalizationConfig& config,
    const std::optional<std::filesystem::path>& landmarks) {
  auto s = std::make_unique<OwnedLocalizer>();
  s->free_mask = map.freeMask();
  if (method == LocalizationMethod::Mcl) {
    makeMcl(map, config.mcl, *s);
  } else {
    makePoseCells(map, config.posecell, landmarks, *s);
  }
  return s;
}

}  // namespace bioloc
