// libFuzzer target: parseRosMapMetadata (maps/ros_map_metadata.hpp) on arbitrary text.
//
// Accepted metadata must satisfy every documented range; the pixel table it implies must
// be monotone (a darker pixel is never less occupied than a lighter one).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "bioloc/maps/ros_map_metadata.hpp"
#include "fuzz_support.hpp"

namespace {

// Occupancy ordered by "how occupied": Free < Unknown < Occupied.
int rank(bioloc::Occupancy o) {
  switch (o) {
    case bioloc::Occupancy::Free:
      return 0;
    case bioloc::Occupancy::Unknown:
      return 1;
    case bioloc::Occupancy::Occupied:
      return 2;
  }
  return -1;
}

void checkPixelTable(const bioloc::RosMapMetadata& meta) {
  const std::array<bioloc::Occupancy, 256> table = bioloc::pixelClassification(meta);
  if (meta.mode == bioloc::RosMapMode::Raw) return;  // raw values above 100 are all unknown
  // Occupancy probability falls with the pixel value, or rises when negated.
  for (std::size_t v = 1; v < table.size(); ++v) {
    const int step = rank(table[v]) - rank(table[v - 1]);
    BIOLOC_FUZZ_CHECK(meta.negate ? step >= 0 : step <= 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bioloc::RosMapMetadata meta;
  try {
    meta = bioloc::parseRosMapMetadata(bioloc::fuzz::asText(data, size), "fuzz.yaml", "/maps");
  } catch (const bioloc::InputError&) {
    return 0;
  }
  BIOLOC_FUZZ_CHECK(!meta.image.empty());
  BIOLOC_FUZZ_CHECK(std::isfinite(meta.resolution) && meta.resolution > 0.0);
  BIOLOC_FUZZ_CHECK(std::isfinite(meta.origin_x) && std::isfinite(meta.origin_y));
  BIOLOC_FUZZ_CHECK(meta.free_thresh >= 0.0 && meta.free_thresh <= meta.occupied_thresh);
  BIOLOC_FUZZ_CHECK(meta.occupied_thresh <= 1.0);
  BIOLOC_FUZZ_CHECK(meta.image_line >= 1);
  checkPixelTable(meta);
  return 0;
}
