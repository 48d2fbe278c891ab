#include "bioloc/frontend/landmark_mapping.hpp"

#include "bioloc/frontend/landmarks/corner_extractor.hpp"

namespace bioloc {

std::vector<StoredViewCell> viewCellsFromScans(const std::vector<PosedScan>& scans,
                                               const ViewCellParams& params,
                                               LandmarkMappingReport* report) {
  validate(params);
  const CornerExtractor extractor(params);
  ViewCells store(params);
  LandmarkMappingReport r;
  std::size_t corners = 0;
  for (const PosedScan& s : scans) {
    ++r.scans;
    const Landmark landmark = extractor.extract(s.scan);
    corners += landmark.corners.size();
    if (landmark.corners.size() < params.min_corners) {
      ++r.without_corners;
      continue;
    }
    if (store.tryRegister(s.robot_pose, landmark)) ++r.registered;
  }
  r.corners_per_scan =
      r.scans > 0 ? static_cast<double>(corners) / static_cast<double>(r.scans) : 0.0;
  if (report != nullptr) *report = r;
  std::vector<StoredViewCell> out;
  out.reserve(store.size());
  for (const ViewCell& c : store.cells()) out.push_back(StoredViewCell{c.id, c.pose, c.landmark});
  return out;
}

std::shared_ptr<ViewCells> makeViewCellStore(const std::vector<StoredViewCell>& cells,
                                             const ViewCellParams& params) {
  auto store = std::make_shared<ViewCells>(params);
  for (const StoredViewCell& c : cells) store->add(c.pose, c.landmark);
  return store;
}

}  // namespace bioloc
