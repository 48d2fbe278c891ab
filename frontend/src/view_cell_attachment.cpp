#include "bioloc/frontend/view_cell_attachment.hpp"

#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/core/posecell/pose_cell_localizer.hpp"
#include "bioloc/frontend/landmark_mapping.hpp"
#include "bioloc/frontend/landmarks/corner_extractor.hpp"

namespace bioloc {

void attachViewCells(MapLocalizer& localizer, const std::filesystem::path& landmarks,
                     const ViewCellParams& params) {
  PoseCellLocalizer* posecell = localizer.poseCells();
  if (posecell == nullptr || !params.enabled) return;
  const std::vector<StoredViewCell> cells = readLandmarksFile(landmarks);
  std::shared_ptr<ViewCells> store;
  try {
    store = makeViewCellStore(cells, params);
  } catch (const std::invalid_argument& e) {
    // e.g. more corners per cell than this configuration's max_corners allows
    throw InputError(landmarks.string(), e.what());
  }
  posecell->attachViewCells(std::make_unique<ViewCellRelocalizer>(
      std::move(store), std::make_shared<CornerExtractor>(params), params));
}

}  // namespace bioloc
