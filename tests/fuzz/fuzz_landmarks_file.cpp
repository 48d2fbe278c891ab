// libFuzzer target: readLandmarksFile (frontend/landmarks/landmarks_file.hpp) on arbitrary
// bytes through a scratch file (the reader takes a path).
//
// An accepted file must give finite poses with theta in (-pi, pi], finite corners, unique
// ids and at most kMaxStoredCorners corners per cell; writeLandmarksFile + readLandmarksFile
// must give it back bit for bit.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <set>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/landmarks/landmarks_file.hpp"
#include "fuzz_support.hpp"

namespace {

void checkCells(const std::vector<bioloc::StoredViewCell>& cells) {
  std::set<std::size_t> ids;
  for (const bioloc::StoredViewCell& cell : cells) {
    BIOLOC_FUZZ_CHECK(ids.insert(cell.id).second);
    BIOLOC_FUZZ_CHECK(std::isfinite(cell.pose.x) && std::isfinite(cell.pose.y));
    BIOLOC_FUZZ_CHECK(cell.pose.theta > -std::numbers::pi && cell.pose.theta <= std::numbers::pi);
    BIOLOC_FUZZ_CHECK(cell.landmark.corners.size() <= bioloc::kMaxStoredCorners);
    for (const Eigen::Vector2f& c : cell.landmark.corners) BIOLOC_FUZZ_CHECK(c.allFinite());
  }
}

bool sameBits(const bioloc::StoredViewCell& a, const bioloc::StoredViewCell& b) {
  // Compared with ==, except that -0 and 0 must not differ in sign either.
  const auto same = [](double x, double y) { return x == y && std::signbit(x) == std::signbit(y); };
  if (a.id != b.id || !same(a.pose.x, b.pose.x) || !same(a.pose.y, b.pose.y) ||
      !same(a.pose.theta, b.pose.theta) || a.landmark.corners.size() != b.landmark.corners.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.landmark.corners.size(); ++i) {
    const Eigen::Vector2f& p = a.landmark.corners[i];
    const Eigen::Vector2f& q = b.landmark.corners[i];
    if (!same(p.x(), q.x()) || !same(p.y(), q.y())) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& dir = bioloc::fuzz::scratch();
  const auto input = dir.write("input.landmarks", bioloc::fuzz::asText(data, size));
  std::vector<bioloc::StoredViewCell> cells;
  try {
    cells = bioloc::readLandmarksFile(input);
  } catch (const bioloc::InputError& e) {
    BIOLOC_FUZZ_CHECK(e.source() == input.string());
    return 0;
  }
  checkCells(cells);

  const auto output = dir.file("roundtrip.landmarks");
  bioloc::writeLandmarksFile(output, cells, "fuzz round trip");
  const std::vector<bioloc::StoredViewCell> back = bioloc::readLandmarksFile(output);
  BIOLOC_FUZZ_CHECK(back.size() == cells.size());
  for (std::size_t i = 0; i < back.size(); ++i) BIOLOC_FUZZ_CHECK(sameBits(cells[i], back[i]));
  return 0;
}
